// Issue 19's editor: zoom and pan over the transfer function's range in data units, "Set range
// to view", Ctrl+click on the volume to add a peak, the peaks' handles (drag, width, removal,
// undo), and the colour legend in the 3D view.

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
#include "test_files.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/transfer_function_panel.h"
#include "ui/transfer/value_axis.h"
#include "ui/views/viewport_widget.h"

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
    void sendMouse(QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons,
                   Qt::KeyboardModifiers modifiers = {}) {
        QMouseEvent event(type, at, editor()->mapToGlobal(at), button, buttons, modifiers);
        QApplication::sendEvent(editor(), &event);
    }
    // A left drag in four moves, as a hand makes it.
    void dragEditor(QPointF from, QPointF to, Qt::KeyboardModifiers modifiers = {}) {
        sendMouse(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
        for (int step = 1; step <= 4; ++step) {
            sendMouse(QEvent::MouseMove, from + (to - from) * (step / 4.0), Qt::NoButton,
                      Qt::LeftButton, modifiers);
        }
        sendMouse(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
    }
    // The data value of entry position `entry` over the function's range.
    double valueOfEntry(double entry) {
        const core::DataRange range = document().transferRange();
        return range.low + (range.high - range.low) * entry / 255.0;
    }
    // On the ramp, a green peak half opaque at entry 100, 10 entries wide.
    void addGreenPeakAtEntry100() {
        document().setTransferFunction(core::TransferFunction(), "ramp");
        document().addTransferPeak(valueOfEntry(100.0), glm::vec4(0.0f, 1.0f, 0.0f, 0.5f),
                                   valueOfEntry(10.0) - valueOfEntry(0.0));
        ASSERT_EQ(document().transferPeaks().size(), 1u);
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

TEST_F(TransferEditUiTest, APeaksHandleSitsAtItsCentreAndOpacity) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    // Entry 100 at x 100 (+ half a pixel to its centre), opacity 0.5 half way down 255 rows.
    const QPointF handle = editor()->peakHandles().position(0);
    EXPECT_NEAR(handle.x(), 100.5, 1e-9);
    EXPECT_NEAR(handle.y(), 128.0, 1e-9);
    EXPECT_EQ(editor()->peakHandles().hit(handle + QPointF(3, 3)), 0u);
    EXPECT_FALSE(editor()->peakHandles().hit(handle + QPointF(12, 0)));
}

TEST_F(TransferEditUiTest, DraggingAPeakMovesItInOneUndoStepThatRestoresItExactly) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    const TransferState before = document().transferState();
    const int undoSteps = document().undoStack().count();
    const QPointF handle = editor()->peakHandles().position(0);
    // Grabbed 2 pixels off its centre; 40 pixels right is entry 140, 51 up is opacity 0.7.
    const QPointF grab = handle + QPointF(2, -1);
    dragEditor(grab, grab + QPointF(40, -51));
    ASSERT_EQ(document().transferPeaks().size(), 1u);
    const core::TransferPeak& moved = document().transferPeaks()[0];
    EXPECT_NEAR(moved.centre, valueOfEntry(140.0), 1e-6 * valueOfEntry(255.0));
    EXPECT_NEAR(moved.colour.a, 0.7f, 1e-6f);
    EXPECT_EQ(moved.width, before.peaks[0].width);
    EXPECT_EQ(moved.colour.g, 1.0f);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);  // four moves, one step
    // The function the views get has it there: the peak's colour and its opacity over the
    // ramp's 140 / 255 = 0.55; the base under it is still the ramp.
    EXPECT_NEAR(document().transferFunction().entry(140).a, 0.7f, 1e-5f);
    EXPECT_NEAR(document().transferFunction().entry(140).g, 1.0f, 1e-5f);
    EXPECT_EQ(document().baseTransferFunction(), core::TransferFunction());

    document().undoStack().undo();
    EXPECT_EQ(document().transferState(), before);
    document().undoStack().redo();
    EXPECT_EQ(document().transferPeaks()[0], moved);
}

TEST_F(TransferEditUiTest, ShiftDragAndTheWheelOverAHandleChangeTheWidth) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    const core::TransferPeak start = document().transferPeaks()[0];
    const QPointF handle = editor()->peakHandles().position(0);
    const int undoSteps = document().undoStack().count();
    dragEditor(handle, handle + QPointF(20, 30), Qt::ShiftModifier);  // 20 entries wider
    const core::TransferPeak widened = document().transferPeaks()[0];
    EXPECT_NEAR(widened.width, valueOfEntry(30.0) - valueOfEntry(0.0), 1e-9 * valueOfEntry(255));
    EXPECT_EQ(widened.centre, start.centre);  // the centre and opacity stay
    EXPECT_EQ(widened.colour, start.colour);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);
    // Two notches up over the dot (the fixture's wheel is at y 128, the dot's row): 1.25^2
    // wider, one step, and the view is not zoomed.
    ASSERT_NEAR(handle.y(), 128.0, 1e-9);
    wheel(int(handle.x()), 1);
    wheel(int(handle.x()), 1);
    EXPECT_FALSE(editor()->isZoomed());
    EXPECT_NEAR(document().transferPeaks()[0].width, widened.width * 1.25 * 1.25, 1e-9);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 2);
}

TEST_F(TransferEditUiTest, RightClickOrDeleteOverAHandleRemovesThePeak) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    const TransferState withPeak = document().transferState();
    const QPointF handle = editor()->peakHandles().position(0);
    sendMouse(QEvent::MouseButtonPress, handle, Qt::RightButton, Qt::RightButton);
    sendMouse(QEvent::MouseButtonRelease, handle, Qt::RightButton, Qt::NoButton);
    EXPECT_TRUE(document().transferPeaks().empty());
    EXPECT_EQ(document().transferFunction(), core::TransferFunction());  // the ramp again
    document().undoStack().undo();
    EXPECT_EQ(document().transferState(), withPeak);

    editor()->setFocus();
    sendMouse(QEvent::MouseMove, handle + QPointF(1, 1), Qt::NoButton, Qt::NoButton);
    QTest::keyClick(editor(), Qt::Key_Delete);
    EXPECT_TRUE(document().transferPeaks().empty());
    // Delete with the mouse elsewhere removes nothing.
    document().undoStack().undo();
    sendMouse(QEvent::MouseMove, QPointF(10, 10), Qt::NoButton, Qt::NoButton);
    QTest::keyClick(editor(), Qt::Key_Delete);
    EXPECT_EQ(document().transferState(), withPeak);
}

TEST_F(TransferEditUiTest, AStrokeAwayFromTheHandlesDrawsTheBaseUnderThePeaks) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    const core::TransferPeaks peaks = document().transferPeaks();
    strokeEditor({200, 250}, {230, 250});  // entries 200 to 230 at row 250: (255 - 250) / 255
    EXPECT_EQ(document().transferPeaks(), peaks);
    EXPECT_FLOAT_EQ(document().baseTransferFunction().entry(215).a, 5.0f / 255.0f);
    EXPECT_EQ(document().transferFunction(), core::applyPeaks(document().baseTransferFunction(),
                                                              peaks, document().transferRange()));
}

TEST_F(TransferEditUiTest, ResetAndLoadStartCleanAndASavedFileHoldsThePeaksInItsEntries) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    const core::TransferFunction flattened = document().transferFunction();
    test::ScratchDir dir;
    const QString path = QString::fromStdString(dir.file("with-peak.json").string());
    ASSERT_TRUE(panel()->saveTo(path));
    panel()->reset();
    EXPECT_TRUE(document().transferPeaks().empty());
    EXPECT_EQ(document().transferFunction(), core::TransferFunction());
    document().undoStack().undo();
    ASSERT_EQ(document().transferPeaks().size(), 1u);
    ASSERT_TRUE(panel()->loadFrom(path));
    EXPECT_TRUE(document().transferPeaks().empty());
    EXPECT_EQ(document().transferFunction(), flattened);  // the 256 entries, peak baked in
}

TEST_F(TransferEditUiTest, ASavedSceneKeepsThePeaksAsObjects) {
    openVolume("phantom:shepp-logan:32");
    addGreenPeakAtEntry100();
    const TransferState saved = document().transferState();
    test::ScratchDir dir;
    const QString path = QString::fromStdString(dir.file("peaks.scene.json").string());
    document().save(path, {});
    document().clear();
    ASSERT_TRUE(document().transferPeaks().empty());
    std::optional<core::VolumeState> volume;
    document().load(path, nullptr, &volume);
    EXPECT_EQ(document().transferState(), saved);
    ASSERT_TRUE(volume);
    EXPECT_EQ(volume->transferPeaks, saved.peaks);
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
