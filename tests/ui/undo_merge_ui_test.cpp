// Which edits merge into one undo step: SceneDocument with the keys the panels and the views
// make (ui/document/merge_key.h). No window: the document is a QObject, the properties panel a
// widget that is never shown.
#include <gtest/gtest.h>

#include <QAction>
#include <QDoubleSpinBox>
#include <memory>

#include "ui/document/merge_key.h"
#include "ui/document/scene_document.h"
#include "ui/panels/properties_panel.h"

namespace voxscope::ui {
namespace {

class UndoMergeTest : public testing::Test {
protected:
    // Ids are never reused, so reaching a given one takes that many additions; each is
    // deleted again, which keeps every snapshot small.
    core::NodeId addNodeWithId(core::NodeId wanted) {
        for (;;) {
            const core::NodeId id = m_document.addNode(core::NodeKind::Sphere, "sphere");
            if (id >= wanted) {
                EXPECT_EQ(id, wanted);
                return id;
            }
            m_document.removeNode(id);
        }
    }

    // One step of a view's drag: what ViewportWidget::dragTranslate passes on.
    void dragStep(core::NodeId id, const MergeKey& drag, float x) {
        core::Transform moved = m_document.scene().node(id).transform;
        moved.translation.x = x;
        m_document.setTransform(id, moved, drag);
    }

    float xOf(core::NodeId id) const { return m_document.scene().node(id).transform.translation.x; }
    int steps() { return m_document.undoStack().count(); }

    SceneDocument m_document;
};

// The old int keys collided: the properties panel's key for the translation of node 991 was
// 10 + 0 * 1000000 + 991 = 1001, the first drag's key in any view, so a drag right after that
// edit merged into it and one undo took back both.
TEST_F(UndoMergeTest, APropertyEditOfNode991ThenTheFirstDragAreTwoUndoSteps) {
    const core::NodeId dragged = m_document.addNode(core::NodeKind::Cube, "cube");
    const core::NodeId edited = addNodeWithId(991);
    m_document.undoStack().clear();
    PropertiesPanel panel(m_document);
    m_document.select(edited);
    panel.transformBox(0, 0)->setValue(2.5);
    ASSERT_EQ(steps(), 1);

    const MergeKey drag = MergeKey::nodeDrag(dragged);
    dragStep(dragged, drag, 0.25f);
    dragStep(dragged, drag, 0.5f);

    EXPECT_EQ(steps(), 2);
    m_document.undoStack().undo();
    EXPECT_FLOAT_EQ(xOf(dragged), 0.0f);
    EXPECT_FLOAT_EQ(xOf(edited), 2.5f) << "the undo of the drag took the property edit too";
}

TEST_F(UndoMergeTest, OneDragIsOneStepAndTheNextDragOfTheSameNodeAnother) {
    const core::NodeId id = m_document.addNode(core::NodeKind::Cube, "cube");
    m_document.undoStack().clear();
    const MergeKey first = MergeKey::nodeDrag(id);
    dragStep(id, first, 0.25f);
    dragStep(id, first, 0.5f);
    EXPECT_EQ(steps(), 1);
    const MergeKey second = MergeKey::nodeDrag(id);
    dragStep(id, second, 0.75f);
    EXPECT_EQ(steps(), 2);
    m_document.undoStack().undo();
    EXPECT_FLOAT_EQ(xOf(id), 0.5f);
}

TEST_F(UndoMergeTest, SuccessiveEditsOfOnePropertyFieldOfOneNodeAreOneStep) {
    const core::NodeId a = m_document.addNode(core::NodeKind::Cube, "a");
    const core::NodeId b = m_document.addNode(core::NodeKind::Cube, "b");
    m_document.undoStack().clear();
    PropertiesPanel panel(m_document);
    m_document.select(a);
    panel.transformBox(0, 0)->setValue(1.0);
    panel.transformBox(0, 1)->setValue(2.0);  // another axis of the same field
    EXPECT_EQ(steps(), 1);
    panel.transformBox(2, 0)->setValue(3.0);  // scale: another field
    EXPECT_EQ(steps(), 2);
    m_document.select(b);
    panel.transformBox(2, 0)->setValue(3.0);  // the same field of another node
    EXPECT_EQ(steps(), 3);
}

TEST_F(UndoMergeTest, TheStepsOfOneRenderSettingsSpinBoxAreOneStep) {
    core::RenderSettings settings = m_document.renderSettings();
    for (const float step : {0.6f, 0.7f}) {
        settings.stepVoxels = step;
        m_document.setRenderSettings(settings, MergeKey::renderSetting(5));
    }
    EXPECT_EQ(steps(), 1);
    settings.phong.ambient = 0.35f;
    m_document.setRenderSettings(settings, MergeKey::renderSetting(0));
    EXPECT_EQ(steps(), 2);
}

TEST_F(UndoMergeTest, OneTransferFunctionStrokeIsOneStep) {
    core::TransferFunction function = m_document.transferFunction();
    const MergeKey stroke = MergeKey::transferStroke();
    for (const int entry : {10, 20}) {
        function.drawLine(entry, 0.5f, entry + 5, 0.5f, core::Channels::all());
        m_document.setTransferFunction(function, "draw", stroke);
    }
    EXPECT_EQ(steps(), 1);
    function.drawLine(100, 0.25f, 110, 0.25f, core::Channels::all());
    m_document.setTransferFunction(function, "draw", MergeKey::transferStroke());
    EXPECT_EQ(steps(), 2);
}

TEST_F(UndoMergeTest, EditsWithoutAKeyNeverMerge) {
    const core::NodeId id = m_document.addNode(core::NodeKind::Cube, "cube");
    m_document.undoStack().clear();
    dragStep(id, MergeKey(), 0.25f);
    dragStep(id, MergeKey(), 0.5f);
    EXPECT_EQ(steps(), 2);
    EXPECT_FALSE(MergeKey().mergesWith(MergeKey()));
}

// The Edit menu's Undo is QUndoStack's action, as the main window makes it: its text must name
// what triggering it (Ctrl+Z) undoes, whatever merged into the top step.
class UndoTextTest : public UndoMergeTest {
protected:
    void SetUp() override {
        m_undo.reset(m_document.undoStack().createUndoAction(nullptr, "&Undo"));
    }
    std::string undoText() const { return m_undo->text().toStdString(); }
    void setWindow(std::optional<core::WindowLevel> window, const MergeKey& drag) {
        core::SliceDisplay display = m_document.slices().display;
        display.window = window;
        m_document.setSliceDisplay(display, drag);
    }

    std::unique_ptr<QAction> m_undo;
};

TEST_F(UndoTextTest, AWindowDragThatEndsWhereItBeganLeavesTheEditBeforeItToUndo) {
    m_document.addTransferPeak(100.0, {1.0f, 0.0f, 0.0f, 0.5f}, 10.0);
    const core::WindowLevel start{200.0, 100.0};
    setWindow(start, {});
    ASSERT_EQ(undoText(), "&Undo Change the slice window");
    const MergeKey drag = MergeKey::sliceWindowDrag();
    setWindow(core::WindowLevel{260.0, 90.0}, drag);
    setWindow(start, drag);  // back where the press was
    EXPECT_EQ(steps(), 2);
    EXPECT_EQ(undoText(), "&Undo Change the slice window");
    m_undo->trigger();  // the window set before the drag
    EXPECT_FALSE(m_document.slices().display.window);
    EXPECT_EQ(undoText(), "&Undo Add a peak at 100");
    m_undo->trigger();
    EXPECT_TRUE(m_document.transferPeaks().empty());
}

TEST_F(UndoTextTest, APeakDragMergedIntoOneStepIsNamedAndUndoneAsOne) {
    m_document.addTransferPeak(100.0, {1.0f, 0.0f, 0.0f, 0.5f}, 10.0);
    setWindow(core::WindowLevel{200.0, 100.0}, {});
    const MergeKey drag = MergeKey::transferPeakDrag();
    for (const double centre : {110.0, 120.0, 130.0}) {
        core::TransferPeak peak = m_document.transferPeaks()[0];
        peak.centre = centre;
        m_document.setTransferPeak(0, peak, drag);
    }
    EXPECT_EQ(steps(), 3);
    EXPECT_EQ(undoText(), "&Undo Change the peak at 100");
    m_undo->trigger();
    EXPECT_DOUBLE_EQ(m_document.transferPeaks()[0].centre, 100.0);
    EXPECT_TRUE(m_document.slices().display.window);  // the window step below stays
    EXPECT_EQ(undoText(), "&Undo Change the slice window");
}

// A save marks the top step clean; an edit after it with the same key is a step of its own (so
// undo comes back to what the file holds), and the Undo text names that step.
TEST_F(UndoTextTest, AfterASaveTheSameDragKeyStartsAStepOfItsOwn) {
    m_document.addTransferPeak(100.0, {1.0f, 0.0f, 0.0f, 0.5f}, 10.0);
    const MergeKey drag = MergeKey::sliceWindowDrag();
    setWindow(core::WindowLevel{200.0, 100.0}, drag);
    m_document.undoStack().setClean();
    setWindow(core::WindowLevel{300.0, 100.0}, drag);
    EXPECT_EQ(steps(), 3);
    EXPECT_EQ(undoText(), "&Undo Change the slice window");
    m_undo->trigger();
    EXPECT_TRUE(m_document.undoStack().isClean());
    EXPECT_EQ(m_document.slices().display.window, (core::WindowLevel{200.0, 100.0}));
    // And a drag back to the saved window, merged into nothing, leaves the scene unmodified.
    const MergeKey back = MergeKey::sliceWindowDrag();
    setWindow(core::WindowLevel{250.0, 100.0}, back);
    EXPECT_FALSE(m_document.undoStack().isClean());
    setWindow(core::WindowLevel{200.0, 100.0}, back);
    EXPECT_TRUE(m_document.undoStack().isClean());
    EXPECT_EQ(undoText(), "&Undo Change the slice window");
}

TEST(MergeKey, KeysOfDifferentSourcesDifferWhateverTheirNumbers) {
    EXPECT_EQ(MergeKey::propertyField(991, 0), MergeKey::propertyField(991, 0));
    EXPECT_NE(MergeKey::propertyField(991, 0), MergeKey::propertyField(991, 1));
    EXPECT_NE(MergeKey::propertyField(991, 0), MergeKey::nodeDrag(991));
    EXPECT_NE(MergeKey::propertyField(core::kNoNode, 0), MergeKey::renderSetting(0));
    EXPECT_NE(MergeKey::nodeDrag(1), MergeKey::nodeDrag(1));
    EXPECT_NE(MergeKey::transferStroke(), MergeKey::transferStroke());
}

}  // namespace
}  // namespace voxscope::ui
