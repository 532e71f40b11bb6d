// Issue 19's editor: zoom and pan over the transfer function's range in data units, "Set range
// to view", Ctrl+click on the volume to add a peak, and the colour legend in the 3D view.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "main_window_fixture.h"
#include "shown_window.h"
#include "ui/main_window.h"
#include "ui/scene_document.h"
#include "ui/transfer_function_editor.h"
#include "ui/transfer_function_panel.h"
#include "ui/value_axis.h"
#include "ui/viewport_widget.h"
#include "ui/volume_loader.h"

namespace voxscope::ui {
namespace {

class TransferEditUiTest : public test::MainWindowTest {
protected:
    ViewportWidget* perspectiveView() { return viewOfKind(core::ViewKind::Perspective); }

    void wheel(int x, int notches, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        const QPointF at(x, 128);
        QWheelEvent event(at, editor()->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches),
                          Qt::NoButton, modifiers, Qt::NoScrollPhase, false);
        QApplication::sendEvent(editor(), &event);
    }
};

TEST_F(TransferEditUiTest, ZoomIsAViewThatLeavesTheFunctionAsItWas) {
    openVolume("phantom:shepp-logan:32");
    const TransferState before = document().transferState();
    const int undoSteps = document().undoStack().count();
    const std::vector<double> wholeTicks = panel()->valueAxis()->ticks();

    wheel(64, 3);  // three notches in, about the entry under x = 64
    EXPECT_TRUE(editor()->isZoomed());
    EXPECT_NEAR(editor()->viewEnd() - editor()->viewStart(), 255.0 / std::pow(1.25, 3), 1e-9);
    EXPECT_NEAR(editor()->entryPositionAt(64), 64.0, 1e-9);  // the entry stayed under the mouse
    // The axis labels the values in view: finer ticks, all inside them.
    const std::vector<double> zoomedTicks = panel()->valueAxis()->ticks();
    ASSERT_FALSE(zoomedTicks.empty());
    EXPECT_NE(zoomedTicks, wholeTicks);
    const core::DataRange range = document().transferRange();
    const auto valueAt = [&](double entry) {
        return range.low + (range.high - range.low) * entry / 255.0;
    };
    EXPECT_GE(zoomedTicks.front(), valueAt(editor()->viewStart()));
    EXPECT_LE(zoomedTicks.back(), valueAt(editor()->viewEnd()));
    // The histogram is counted over the values in view.
    EXPECT_NEAR(editor()->shownHistogram().domain.low, valueAt(editor()->viewStart()), 1e-3);

    const double start = editor()->viewStart();
    wheel(64, -1, Qt::ShiftModifier);  // Shift+wheel down pans towards higher values
    EXPECT_GT(editor()->viewStart(), start);
    wheel(64, -3);
    wheel(200, -5);
    EXPECT_FALSE(editor()->isZoomed());
    EXPECT_EQ(document().transferState(), before);  // bytes equal: the function never changed
    EXPECT_EQ(document().undoStack().count(), undoSteps);
    EXPECT_EQ(panel()->valueAxis()->ticks(), wholeTicks);
}

TEST_F(TransferEditUiTest, AStrokeWhileZoomedEditsOnlyTheEntriesInView) {
    openVolume("phantom:shepp-logan:32");
    const core::TransferFunction before = document().transferFunction();
    wheel(128, 4);
    const int first = int(std::ceil(editor()->viewStart()));
    const int last = int(std::floor(editor()->viewEnd()));
    strokeEditor({0, 0}, {255, 0});  // the top edge across the whole editor: opacity and colour 1
    const core::TransferFunction& after = document().transferFunction();
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        if (i < first || i > last) {
            EXPECT_EQ(after.entry(i), before.entry(i)) << i;
        } else {
            EXPECT_EQ(after.entry(i), glm::vec4(1.0f)) << i;
        }
    }
}

TEST_F(TransferEditUiTest, SetRangeToViewNarrowsTheRangeAsOneUndoStep) {
    openVolume("phantom:shepp-logan:32");
    // The ramp: linear, so its colour at a value is the same over any range, to rounding.
    document().setTransferFunction(core::TransferFunction(), "ramp");
    const TransferState before = document().transferState();
    EXPECT_FALSE(panel()->rangeToViewButton()->isEnabled());
    wheel(100, 3);
    ASSERT_TRUE(panel()->rangeToViewButton()->isEnabled());
    const core::DataRange whole = document().transferRange();
    const auto valueAt = [&](double entry) {
        return whole.low + (whole.high - whole.low) * entry / 255.0;
    };
    const core::DataRange view{valueAt(editor()->viewStart()), valueAt(editor()->viewEnd())};
    const double middle = 0.5 * (view.low + view.high);
    const core::ValueDomain wholeDomain = document().valueDomain();
    const glm::vec4 colourBefore =
        before.function.classify(float(middle), wholeDomain);  // raw = data for the phantom

    const int undoSteps = document().undoStack().count();
    QTest::mouseClick(panel()->rangeToViewButton(), Qt::LeftButton);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);
    EXPECT_FALSE(editor()->isZoomed());
    EXPECT_NEAR(document().transferRange().low, view.low, 1e-9);
    EXPECT_NEAR(document().transferRange().high, view.high, 1e-9);
    // The same colour at the same value, now over the narrower range.
    const glm::vec4 colourAfter =
        document().transferFunction().classify(float(middle), document().valueDomain());
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(colourAfter[c], colourBefore[c], 1e-5f) << c;
    }
    document().undoStack().undo();
    EXPECT_EQ(document().transferState(), before);
}

TEST_F(TransferEditUiTest, CtrlClickOnTheVolumeAddsAPeakAtTheValueItShows) {
    openVolume("phantom:shepp-logan:32");
    ViewportWidget* view = perspectiveView();
    ASSERT_TRUE(view);
    QTest::qWait(200);
    const QPoint centre(view->width() / 2, view->height() / 2);
    const std::optional<double> value = document().valueShownAlong(view->rayAt(centre));
    ASSERT_TRUE(value);
    const TransferState before = document().transferState();
    const int undoSteps = document().undoStack().count();

    QTest::mouseClick(view, Qt::LeftButton, Qt::ControlModifier, centre);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);
    // The entry nearest the value has the peak's colour and opacity.
    const core::DataRange range = document().transferRange();
    const int entry = int(std::lround((*value - range.low) / (range.high - range.low) * 255.0));
    const glm::vec4 peak = document().transferFunction().entry(entry);
    const QColor colour = panel()->peakColour();
    // Within half an entry of the centre the Gaussian (2% of the range wide, 5.1 entries)
    // weighs more than exp(-0.5 (0.5 / 5.1)^2) = 0.995.
    EXPECT_NEAR(peak.r, float(colour.redF()), 0.005f);
    EXPECT_NEAR(peak.g, float(colour.greenF()), 0.005f);
    EXPECT_NEAR(peak.b, float(colour.blueF()), 0.005f);
    EXPECT_GE(peak.a, 0.995f * float(colour.alphaF()));
    // The next frame carries it, and says how long from the click.
    QTRY_VERIFY_WITH_TIMEOUT(view->lastPeakMs().has_value(), 20000);
    EXPECT_GT(*view->lastPeakMs(), 0.0);

    document().undoStack().undo();
    EXPECT_EQ(document().transferState(), before);
}

TEST_F(TransferEditUiTest, APeakIsAGaussianInDataUnits) {
    openVolume("phantom:shepp-logan:32");  // 16-bit, raw = data units
    document().setTransferFunction(core::TransferFunction(), "ramp");
    const core::DataRange range = document().transferRange();
    const double centre = range.low + (range.high - range.low) * 100.0 / 255.0;  // entry 100
    const double width = (range.high - range.low) * 10.0 / 255.0;                // 10 entries
    const glm::vec4 colour(0.0f, 1.0f, 0.0f, 0.8f);
    const int undoSteps = document().undoStack().count();
    document().addTransferPeak(centre, colour, width);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);
    const core::TransferFunction& function = document().transferFunction();
    EXPECT_NEAR(function.entry(100).g, 1.0f, 1e-6f);  // the centre: the peak's colour
    EXPECT_NEAR(function.entry(100).a, 0.8f, 1e-6f);
    // One standard deviation away the weight is exp(-1/2) = 0.6065: green moves from the
    // ramp's 110/255 that far towards 1, opacity is the larger of 110/255 and 0.8 * 0.6065.
    const float weight = std::exp(-0.5f);
    EXPECT_NEAR(function.entry(110).g, 110.0f / 255.0f + (1.0f - 110.0f / 255.0f) * weight, 1e-5f);
    EXPECT_NEAR(function.entry(110).a, 0.8f * weight, 1e-5f);
    EXPECT_EQ(function.entry(200), core::TransferFunction::rampEntry(200));  // 10 sd away
}

TEST_F(TransferEditUiTest, TheViewMenuShowsTheLegendInThe3DView) {
    openVolume("phantom:shepp-logan:32");
    QAction* legend = nullptr;
    for (QAction* action : m_window->findChildren<QAction*>()) {
        if (action->text() == "Colour &legend") {
            legend = action;
        }
    }
    ASSERT_TRUE(legend);
    EXPECT_FALSE(perspectiveView()->legendVisible());
    legend->trigger();
    EXPECT_TRUE(perspectiveView()->legendVisible());
    legend->trigger();
    EXPECT_FALSE(perspectiveView()->legendVisible());
}

}  // namespace
}  // namespace voxscope::ui
