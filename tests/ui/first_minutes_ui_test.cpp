// What a new user trips over in the first minutes, each driven as a user drives it:
// File > New, opening a second volume, the histogram and curves of the editor, the View menu.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QWheelEvent>
#include <memory>

#include "core/transfer/auto_transfer.h"
#include "modal_answerer.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/properties_panel.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/transfer_function_panel.h"
#include "ui/views/viewport_widget.h"

namespace voxscope::ui {
namespace {

using test::ModalAnswerer;

class FirstMinutesTest : public ::testing::Test {
protected:
    void SetUp() override { m_window = test::showMainWindow(); }
    void TearDown() override { test::closeWithoutAsking(m_window); }

    SceneDocument& document() { return m_window->document(); }

    void openVolume(const QString& source, bool askFirst) {
        QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
        m_window->openVolume(source, askFirst);
        ASSERT_TRUE(finished.wait(30000));
    }

    QMenu* menu(const QString& title) const {
        for (QAction* action : m_window->menuBar()->actions()) {
            if (action->text() == title) {
                return action->menu();
            }
        }
        return nullptr;
    }

    std::unique_ptr<MainWindow> m_window;
};

core::TransferFunction redFunction() {
    core::TransferFunction function;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        function.setEntry(i, {1.0f, 0.0f, 0.0f, 0.5f});
    }
    return function;
}

TEST_F(FirstMinutesTest, FileNewResetsTheTransferFunctionAndTheRenderSettings) {
    openVolume("phantom:marschner-lobb:16", false);
    document().setTransferFunction(redFunction(), "red");
    core::RenderSettings mip;
    mip.mode = core::RenderMode::MaximumIntensityProjection;
    document().setRenderSettings(mip);
    document().undoStack().setClean();  // as if saved: New does not ask
    test::fileMenuAction(*m_window, "&New")->trigger();
    EXPECT_TRUE(document().scene().empty());
    EXPECT_EQ(document().transferFunction(), core::TransferFunction());
    EXPECT_EQ(document().renderSettings(), core::RenderSettings());
}

// A second volume arrives centred with its own automatic function (not the
// ramp), nor with the first one's placement and function; one undo brings both back.
TEST_F(FirstMinutesTest, AnotherVolumeArrivesCentredWithItsOwnFunctionAndOneUndoBringsTheOldBack) {
    openVolume("phantom:marschner-lobb:16", false);
    const core::NodeId node = document().volumeNode();
    core::Transform moved;
    moved.translation = {0.7f, -0.2f, 0.1f};
    moved.scale = glm::vec3(2.0f);
    document().setTransform(node, moved);
    document().setTransferFunction(redFunction(), "red");
    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::Yes));
    openVolume("phantom:shepp-logan:20", true);
    ASSERT_EQ(answerer.seen().size(), 1u);  // "Replace the volume?"
    EXPECT_EQ(document().volumeNode(), node);
    EXPECT_EQ(document().scene().node(node).transform, core::Transform());
    EXPECT_EQ(document().transferFunction(),
              core::automaticTransferFunction(*document().loadedVolume().volume));
    document().undoStack().undo();
    EXPECT_EQ(document().scene().node(node).transform, moved);
    EXPECT_EQ(document().transferFunction(), redFunction());
}

// The lobster's histogram is one background bin and a low plateau: on the linear scale the
// plateau must still show, and the bin that towers over it is cut and marked.
TEST_F(FirstMinutesTest, TheLinearHistogramShowsTheBinsUnderADominantOne) {
    LoadedVolume loaded;
    loaded.volume = std::make_shared<const core::Volume>(glm::ivec3(2), glm::vec3(1.0f),
                                                         core::VoxelType::UInt8);
    loaded.histogram.counts.fill(1000);
    loaded.histogram.counts[0] = 1000000;
    loaded.histogram.counts[7] = 500;
    loaded.source = "histogram";
    document().setVolume(loaded);
    TransferFunctionEditor* editor = m_window->transferFunctionPanel()->editor();
    editor->setLogarithmic(false);
    EXPECT_EQ(editor->barHeight(0), TransferFunctionEditor::kSize);
    EXPECT_TRUE(editor->barIsCut(0));
    // The plateau fills the height (by the old largest-bin scale it was 1000 / 10^6: no pixel).
    EXPECT_EQ(editor->barHeight(100), TransferFunctionEditor::kSize);
    EXPECT_FALSE(editor->barIsCut(100));
    EXPECT_EQ(editor->barHeight(7), TransferFunctionEditor::kSize / 2);
}

// On the ramp the four curves lie on one diagonal: it is drawn in stripes of all four colours.
TEST(TransferFunctionEditorCurves, CurvesOnOneLineTakeTurnsInStripes) {
    const core::TransferFunction ramp;
    int owned[4] = {0, 0, 0, 0};
    for (int entry = 0; entry + 1 < TransferFunctionEditor::kSize; ++entry) {
        int owners = 0;
        for (int channel = 0; channel < 4; ++channel) {
            if (TransferFunctionEditor::segmentOwner(ramp, entry, channel) == channel) {
                ++owned[channel];
                ++owners;
            }
        }
        EXPECT_EQ(owners, 1) << "entry " << entry;  // one colour per segment, never hidden
    }
    for (int channel = 0; channel < 4; ++channel) {
        EXPECT_GT(owned[channel], 50) << "channel " << channel;
    }
    // Curves apart each draw their own segments.
    core::TransferFunction apart = ramp;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        apart.setEntry(i, {1.0f, 0.5f, 0.25f, 0.0f});
    }
    for (int channel = 0; channel < 4; ++channel) {
        EXPECT_EQ(TransferFunctionEditor::segmentOwner(apart, 10, channel), channel);
    }
}

// With nothing selected the Properties panel says how to select, instead of greyed-out
// placeholder numbers (scale 0.001, shininess 1).
TEST_F(FirstMinutesTest, ThePropertiesPanelGivesAHintWhileNothingIsSelected) {
    auto* hint = m_window->properties()->findChild<QLabel*>("propertiesHint");
    ASSERT_NE(hint, nullptr);
    openVolume("phantom:marschner-lobb:16", false);
    auto* fields = m_window->properties()->findChild<QLineEdit*>();
    ASSERT_NE(fields, nullptr);
    EXPECT_FALSE(hint->isVisible());  // the new volume is selected
    EXPECT_TRUE(fields->isVisible());
    document().select(core::kNoNode);
    EXPECT_TRUE(hint->isVisible());
    EXPECT_FALSE(fields->isVisible());
}

TEST_F(FirstMinutesTest, AClosedPanelComesBackFromTheViewMenu) {
    QMenu* view = menu("&View");
    ASSERT_NE(view, nullptr);
    QMenu* panels = nullptr;
    for (QAction* action : view->actions()) {
        if (action->menu() && action->text() == "&Panels") {
            panels = action->menu();
        }
    }
    ASSERT_NE(panels, nullptr);
    ASSERT_EQ(panels->actions().size(), 4);
    auto* dock = m_window->findChild<QDockWidget*>("transferFunctionDock");
    ASSERT_NE(dock, nullptr);
    dock->close();
    ASSERT_FALSE(dock->isVisible());
    for (QAction* action : panels->actions()) {
        if (action->text() == "Transfer function") {
            action->trigger();
        }
    }
    EXPECT_TRUE(dock->isVisible());
}

TEST_F(FirstMinutesTest, TheFileMenuOpensVolumesAndTheStatusBarDescribesTheVolume) {
    EXPECT_NE(test::fileMenuAction(*m_window, "Open &volume..."), nullptr);
    openVolume("phantom:marschner-lobb:16", false);
    auto* info = m_window->statusBar()->findChild<QLabel*>("volumeInfoLabel");
    ASSERT_NE(info, nullptr);
    const core::ValueRange range = document().loadedVolume().volume->valueRange();
    EXPECT_EQ(info->text(),
              QString("16x16x16 voxels, values %1 to %2 (8-bit)").arg(range.min).arg(range.max))
        << info->text().toStdString();
    EXPECT_EQ(info->toolTip(),
              QString("16x16x16 voxels, spacing 1 x 1 x 1, values %1 to %2 (8-bit)")
                  .arg(range.min)
                  .arg(range.max));
}

// Item 9: once a view is still its picture refines, frame by frame (each jittered on), up to
// ViewportWidget::kDefaultRefineFrames or the time budget (under the sanitizers a frame can take
// a second, so fewer); a turn of the wheel starts again from one frame. The CPU views keep the
// average in their picture, which must differ from a single frame's.
TEST(StillViews, RefineUntilTheirFramesAreAveragedAndStartAgainOnInteraction) {
    for (const auto drawing : {MainWindow::ViewDrawing::OpenGl, MainWindow::ViewDrawing::Cpu}) {
        std::unique_ptr<MainWindow> window = test::showMainWindow({900, 700}, drawing);
        QSignalSpy finished(window->volumeLoader(), &VolumeLoader::finished);
        window->openVolume("phantom:shepp-logan-modified:48", false);
        ASSERT_TRUE(finished.wait(30000));
        ViewportWidget* view = window->viewport(0);
        const auto refined = [&] { return !view->refining(); };
        EXPECT_TRUE(QTest::qWaitFor(refined, 60000)) << "frames " << view->framesAveraged();
        EXPECT_GE(view->framesAveraged(), 2u);
        EXPECT_LE(view->framesAveraged(), ViewportWidget::kDefaultRefineFrames);
        QTest::qWait(50);  // the last frame's picture painted
        const QImage averaged = view->grab().toImage();

        QWheelEvent wheel(QPointF(200, 150), view->mapToGlobal(QPointF(200, 150)), QPoint(),
                          QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
        EXPECT_TRUE(view->isInteracting());
        EXPECT_TRUE(QTest::qWaitFor([&] { return view->framesAveraged() <= 1; }, 5000));
        EXPECT_TRUE(QTest::qWaitFor(refined, 60000)) << "frames " << view->framesAveraged();
        EXPECT_GE(view->framesAveraged(), 2u);

        if (drawing == MainWindow::ViewDrawing::Cpu) {
            const QImage single = view->grabFramebuffer();  // one frame, drawn now
            ASSERT_EQ(single.size(), averaged.size() * averaged.devicePixelRatio());
            EXPECT_NE(single.convertToFormat(QImage::Format_RGB888),
                      averaged.convertToFormat(QImage::Format_RGB888));
        }
        test::closeWithoutAsking(window);
    }
}

// Item 5: the window's one-key shortcuts work while it has the keyboard, so a window that opens
// takes it (without a window manager nobody gives it: W did nothing until a view was clicked),
// and gets it back when a dialog of its closes.
TEST(Keyboard, TheWindowTakesTheKeyboardWhenItOpensAndAfterItsDialogs) {
    auto window = std::make_unique<MainWindow>();
    window->resize(900, 700);
    window->show();  // no click, no activateWindow from here
    QTRY_COMPARE(QApplication::activeWindow(), window.get());

    QAction* move = nullptr;
    for (QAction* action : window->findChildren<QAction*>()) {
        move = action->text() == "Move (W)" ? action : move;
    }
    ASSERT_NE(move, nullptr);
    EXPECT_FALSE(move->isChecked());
    QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : window.get(),
                    Qt::Key_W);
    EXPECT_TRUE(move->isChecked());

    QDialog dialog(window.get());
    dialog.show();
    dialog.activateWindow();
    QTRY_COMPARE(QApplication::activeWindow(), &dialog);
    dialog.close();
    QTRY_COMPARE(QApplication::activeWindow(), window.get());
    test::closeWithoutAsking(window);
}

}  // namespace
}  // namespace voxscope::ui
