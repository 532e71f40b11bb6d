// A projection reads like a radiograph until the user picks a function: choosing MIP, MinIP or
// the average over the automatic function brings the opaque grey over the window of what the
// projection shows, in the same undo step; back in DVR the automatic function returns; a
// function of the user's is never replaced.
#include <gtest/gtest.h>

#include "core/cpu/projection_look.h"
#include "main_window_fixture.h"
#include "ui/transfer/transfer_presets.h"

namespace voxscope::ui {
namespace {

class ProjectionLookUiTest : public test::MainWindowTest {
protected:
    void SetUp() override {
        MainWindowTest::SetUp();
        openVolume("phantom:shepp-logan-modified:24");
    }

    void chooseMode(core::RenderMode mode) {
        core::RenderSettings settings = document().renderSettings();
        settings.mode = mode;
        document().setRenderSettings(settings);
    }

    core::TransferFunction automatic() {
        return automaticFunction(*document().loadedVolume().volume,
                                 &document().loadedVolume().histogram);
    }

    // The window the projection of the phantom shows from the 3D view's first camera.
    core::DataRange windowOf(core::RenderMode mode) {
        core::RenderSettings settings = document().renderSettings();
        settings.mode = mode;
        const core::Volume& volume = *document().loadedVolume().volume;
        const auto window = core::projectionWindowOf(volume, settings, core::OrbitCamera(), {1, 1});
        EXPECT_TRUE(window);
        return core::dataRangeOf(window.value_or(core::ValueDomain{}), volume.units());
    }
};

TEST_F(ProjectionLookUiTest, AProjectionOverTheAutomaticFunctionIsGreyThroughItsWindow) {
    ASSERT_EQ(document().baseTransferFunction(), automatic());
    const core::DataRange mipWindow = windowOf(core::RenderMode::MaximumIntensityProjection);
    const core::DataRange averageWindow = windowOf(core::RenderMode::AverageIntensityProjection);
    // The mean along a ray is darker than its largest value.
    EXPECT_LT(averageWindow.high, mipWindow.high);

    chooseMode(core::RenderMode::MaximumIntensityProjection);
    EXPECT_EQ(document().baseTransferFunction(), core::opaqueGreyRamp());
    EXPECT_EQ(document().transferState().range, mipWindow);
    chooseMode(core::RenderMode::AverageIntensityProjection);
    EXPECT_EQ(document().transferState().range, averageWindow);

    chooseMode(core::RenderMode::DirectVolumeRendering);
    EXPECT_EQ(document().baseTransferFunction(), automatic());
    EXPECT_FALSE(document().transferState().range);
}

TEST_F(ProjectionLookUiTest, UndoGivesBackTheModeAndTheFunctionTogether) {
    const int steps = document().undoStack().count();
    chooseMode(core::RenderMode::MaximumIntensityProjection);
    EXPECT_EQ(document().undoStack().count(), steps + 1);
    document().undoStack().undo();
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::DirectVolumeRendering);
    EXPECT_EQ(document().baseTransferFunction(), automatic());
    document().undoStack().redo();
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::MaximumIntensityProjection);
    EXPECT_EQ(document().baseTransferFunction(), core::opaqueGreyRamp());
}

TEST_F(ProjectionLookUiTest, AFunctionOfTheUsersStaysInEveryMode) {
    core::TransferFunction red;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        red.setEntry(i, {1.0f, 0.0f, 0.0f, float(i) / 255.0f});
    }
    document().setTransferFunction(red, "red");
    chooseMode(core::RenderMode::MaximumIntensityProjection);
    EXPECT_EQ(document().baseTransferFunction(), red);
    chooseMode(core::RenderMode::DirectVolumeRendering);
    EXPECT_EQ(document().baseTransferFunction(), red);
}

// An uncut MinIP of a scan is the air round it everywhere: the 3D view says how to see inside.
TEST_F(ProjectionLookUiTest, AnUncutMinimumProjectionSaysToCropIntoTheBody) {
    ViewportWidget* view = viewOfKind(core::ViewKind::Perspective);
    ASSERT_TRUE(view);
    EXPECT_FALSE(view->labelText().contains("crop into the body"));
    chooseMode(core::RenderMode::MinimumIntensityProjection);
    EXPECT_TRUE(view->labelText().contains("crop into the body"))
        << view->labelText().toStdString();
    EXPECT_FALSE(viewOfKind(core::ViewKind::Top)->labelText().contains("crop into the body"));
    core::RenderSettings cropped = document().renderSettings();
    cropped.crop.low = glm::vec3(0.3f);
    cropped.crop.high = glm::vec3(0.7f);
    document().setRenderSettings(cropped);
    EXPECT_FALSE(view->labelText().contains("crop into the body"));
}

}  // namespace
}  // namespace voxscope::ui
