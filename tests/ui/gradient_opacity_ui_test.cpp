// The fifth curve: the transfer-function panel's "Gradient opacity" check box and its editor,
// each edit one undo step of the document.
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QMouseEvent>

#include "main_window_fixture.h"
#include "ui/document/scene_document.h"
#include "ui/transfer/gradient_opacity_editor.h"
#include "ui/transfer/transfer_function_panel.h"

namespace voxscope::ui {
namespace {

class GradientOpacityUiTest : public test::MainWindowTest {
protected:
    GradientOpacityEditor* curve() { return panel()->gradientOpacityEditor(); }
    const core::GradientOpacity& function() { return document().renderSettings().gradientOpacity; }

    void send(QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons buttons) {
        QMouseEvent event(type, at, curve()->mapToGlobal(at), button, buttons, Qt::NoModifier);
        QApplication::sendEvent(curve(), &event);
    }
    // One left-button stroke in one jump: the line must fill the gap.
    void stroke(QPoint from, QPoint to) {
        send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
        send(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
        send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
    }
};

TEST_F(GradientOpacityUiTest, TheCheckBoxSwitchesItOnWithAFirstCurveAndUndoSwitchesItOff) {
    openVolume("phantom:shepp-logan:32");
    EXPECT_FALSE(function().enabled());
    EXPECT_FALSE(curve()->isVisible());
    const int steps = document().undoStack().count();

    panel()->gradientOpacityBox()->setChecked(true);
    EXPECT_TRUE(function().enabled());
    EXPECT_TRUE(curve()->isVisible());
    EXPECT_EQ(document().undoStack().count(), steps + 1);
    // The first curve fades small magnitudes: 0 at 0, 1 from a quarter of the span on.
    EXPECT_EQ(function().factors().front(), 0.0f);
    EXPECT_EQ(function().factors().back(), 1.0f);
    EXPECT_GT(function().maxMagnitude(), 0.0f);
    // The backdrop counts the phantom's voxels: most have no gradient at all.
    ASSERT_EQ(curve()->histogram().size(), std::size_t(GradientOpacityEditor::kWidth));
    EXPECT_GT(curve()->histogram().front(), 1000.0);

    document().undoStack().undo();
    EXPECT_FALSE(function().enabled());
    EXPECT_FALSE(panel()->gradientOpacityBox()->isChecked());
    EXPECT_FALSE(curve()->isVisible());
}

TEST_F(GradientOpacityUiTest, AStrokeSetsTheFactorsUnderItAsOneUndoStep) {
    openVolume("phantom:shepp-logan:32");
    panel()->gradientOpacityBox()->setChecked(true);
    const core::GradientOpacity before = function();
    const int steps = document().undoStack().count();

    // The top edge from entry 10 to 200 in one jump: factor 1 on every entry between.
    stroke({10, 0}, {200, 0});
    for (int i = 10; i <= 200; ++i) {
        EXPECT_EQ(function().factors()[std::size_t(i)], 1.0f) << "entry " << i;
    }
    EXPECT_EQ(function().factors()[5], before.factors()[5]);  // outside the stroke: as it was
    // The bottom edge: factor 0.
    stroke({0, GradientOpacityEditor::kHeight - 1}, {3, GradientOpacityEditor::kHeight - 1});
    EXPECT_EQ(function().factors()[2], 0.0f);
    EXPECT_EQ(document().undoStack().count(), steps + 2);

    document().undoStack().undo();
    document().undoStack().undo();
    EXPECT_EQ(function(), before);
}

}  // namespace
}  // namespace voxscope::ui
