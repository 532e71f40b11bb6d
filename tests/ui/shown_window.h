#pragma once

// The main window as the widget tests use it: made, sized, shown and exposed; and closed at the
// end without the unsaved-edits question (its answer is tested on its own).
#include <gtest/gtest.h>

#include <QSize>
#include <QTest>
#include <memory>

#include "ui/main_window.h"
#include "ui/scene_document.h"

namespace voxscope::test {

inline std::unique_ptr<ui::MainWindow> showMainWindow(
    QSize size = {1200, 900},
    ui::MainWindow::ViewDrawing drawing = ui::MainWindow::ViewDrawing::Automatic) {
    auto window = std::make_unique<ui::MainWindow>(drawing);
    window->resize(size);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    return window;
}

inline void closeWithoutAsking(std::unique_ptr<ui::MainWindow>& window) {
    if (window) {
        window->document().undoStack().setClean();
        window->close();
        window.reset();
    }
}

}  // namespace voxscope::test
