#pragma once

// The main window as the widget tests use it: made, sized, shown and exposed; its File menu's
// actions; and closed at the end without the unsaved-edits question (its answer is tested on
// its own).
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCursor>
#include <QMenu>
#include <QMenuBar>
#include <QSize>
#include <QStatusBar>
#include <QTest>
#include <memory>

#include "ui/document/scene_document.h"
#include "ui/shell/main_window.h"

namespace voxscope::test {

inline std::unique_ptr<ui::MainWindow> showMainWindow(
    QSize size = {1200, 900},
    ui::MainWindow::ViewDrawing drawing = ui::MainWindow::ViewDrawing::OpenGl) {
    auto window = std::make_unique<ui::MainWindow>(drawing);
    window->resize(size);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    // Keys go to the view under the pointer: it starts over the status bar, away from them all,
    // wherever the X server left it.
    QCursor::setPos(window->statusBar()->mapToGlobal(QPoint(4, 4)));
    return window;
}

// Puts the pointer over the middle of a widget, as a hand on the mouse does, and says whether
// the application now finds it there.
inline bool hover(QWidget* widget) {
    QCursor::setPos(widget->mapToGlobal(widget->rect().center()));
    QCoreApplication::processEvents();
    // A widget that lets the mouse through (a view's surface) is found as the view under it.
    QWidget* under = QApplication::widgetAt(QCursor::pos());
    return under && (under == widget || widget->isAncestorOf(under) || under->isAncestorOf(widget));
}

// The action of this text in a menu of the menu bar (its title as "&File"), as a person would
// pick it.
inline QAction* menuAction(const ui::MainWindow& window, const QString& menuTitle,
                           const QString& text) {
    for (QAction* menu : window.menuBar()->actions()) {
        if (menu->text() == menuTitle) {
            for (QAction* action : menu->menu()->actions()) {
                if (action->text() == text) {
                    return action;
                }
            }
        }
    }
    ADD_FAILURE() << "no " << menuTitle.toStdString() << " menu action " << text.toStdString();
    return nullptr;
}

inline QAction* fileMenuAction(const ui::MainWindow& window, const QString& text) {
    return menuAction(window, "&File", text);
}

inline void closeWithoutAsking(std::unique_ptr<ui::MainWindow>& window) {
    if (window) {
        window->document().undoStack().setClean();
        window->close();
        window.reset();
    }
}

}  // namespace voxscope::test
