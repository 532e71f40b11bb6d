// A projection's look before the user picks a function: the values each ray projects, and the
// window over them that leaves out the extremes, worked out by hand.
#include "core/cpu/projection_look.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/scene/still_frame.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

// 0..999 in a shuffled order: the value below which half a percent of them lie is the one at
// index floor(0.005 * 999) = 4 of the sorted list, the one above which half a percent lie is
// at floor(0.995 * 999) = 994.
TEST(ProjectionWindow, LeavesOutHalfAPercentAtEachEnd) {
    std::vector<float> values(1000);
    std::iota(values.begin(), values.end(), 0.0f);
    std::shuffle(values.begin(), values.end(), std::mt19937(7));
    const std::optional<ValueDomain> window = projectionWindow(values);
    ASSERT_TRUE(window);
    EXPECT_EQ(window->low, 4.0f);
    EXPECT_EQ(window->high, 994.0f);
}

TEST(ProjectionWindow, NoneWithoutValuesOrWhereAllAreOne) {
    EXPECT_FALSE(projectionWindow({}));
    EXPECT_FALSE(projectionWindow(std::vector<float>(50, 3.0f)));
}

// Front half 0, back half 200 along every ray head on: the samples (at half a voxel, the ramp
// between voxels 15 and 16 read symmetrically) average to 100 exactly, the largest is 200 and
// the smallest 0. Seen orthographically 1.5 high on a grid of 16, pixel centres lie at
// -0.703 + 0.094 i, and those of i = 3..12 fall in the unit box (none on its faces): 100 of
// the 256 rays meet it, the other 156 are left out.
TEST(ProjectedValues, AreEachRaysLargestSmallestOrMeanSample) {
    const Volume volume = test::slabVolume(0, 200, 16, 32);
    const TransferFunction function;
    const VolumeScene scene{volume, function, defaultValueDomain(volume)};
    const StillView view = orbitView(test::headOn(), 16, 16);
    const glm::mat4 worldFromClip = glm::inverse(view.projection * view.view);
    for (const auto& [mode, expected] :
         {std::pair{RenderMode::MaximumIntensityProjection, 200.0f},
          std::pair{RenderMode::MinimumIntensityProjection, 0.0f},
          std::pair{RenderMode::AverageIntensityProjection, 100.0f}}) {
        RenderSettings settings;
        settings.mode = mode;
        const std::vector<float> values = projectedValues(scene, settings, worldFromClip, 16);
        ASSERT_EQ(values.size(), 100u) << renderModeName(mode);
        for (const float value : values) {
            EXPECT_NEAR(value, expected, 1e-3f) << renderModeName(mode);
        }
    }
}

TEST(OpaqueGreyRamp, GoesFromOpaqueBlackToOpaqueWhite) {
    const TransferFunction function = opaqueGreyRamp();
    EXPECT_EQ(function.entry(0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(function.entry(51), glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    EXPECT_EQ(function.entry(255), glm::vec4(1.0f));
}

}  // namespace
}  // namespace voxscope::core
