#pragma once

// The fixture the widget tests of a whole window share: a shown main window, a volume opened
// through the application's own path, the views by kind and strokes on the transfer-function
// editor.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <memory>

#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/transfer_function_panel.h"
#include "ui/views/viewport_widget.h"

namespace voxscope::test {

class MainWindowTest : public testing::Test {
protected:
    void SetUp() override { m_window = showMainWindow({1400, 1000}); }
    void TearDown() override { closeWithoutAsking(m_window); }

    // Opens through the same code path as Add > Volume (the dialog itself bypassed) and waits.
    void openVolume(const QString& source) {
        QSignalSpy finished(m_window->volumeLoader(), &ui::VolumeLoader::finished);
        m_window->openVolume(source);
        ASSERT_TRUE(finished.wait(30000));
        ASSERT_TRUE(document().loadedVolume().volume);
    }

    ui::SceneDocument& document() { return m_window->document(); }
    // The view of this kind among the four (which index holds which is the grid's business).
    ui::ViewportWidget* viewOfKind(core::ViewKind kind) {
        for (int index = 0; index < 4; ++index) {
            if (m_window->viewport(index)->camera().kind == kind) {
                return m_window->viewport(index);
            }
        }
        return nullptr;
    }
    ui::TransferFunctionPanel* panel() { return m_window->transferFunctionPanel(); }
    ui::TransferFunctionEditor* editor() { return panel()->editor(); }

    // A left-button stroke on the editor in one jump: the line must fill the gap.
    void strokeEditor(QPoint from, QPoint to) {
        QMouseEvent press(QEvent::MouseButtonPress, from, editor()->mapToGlobal(from),
                          Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(editor(), &press);
        QMouseEvent move(QEvent::MouseMove, to, editor()->mapToGlobal(to), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(editor(), &move);
        QMouseEvent release(QEvent::MouseButtonRelease, to, editor()->mapToGlobal(to),
                            Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(editor(), &release);
    }

    std::unique_ptr<ui::MainWindow> m_window;
};

}  // namespace voxscope::test
