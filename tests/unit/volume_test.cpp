#include "core/volume/volume.h"

#include <gtest/gtest.h>

namespace voxscope::core {
namespace {

TEST(Volume, NormalizedExtentPutsTheLongestPhysicalSideAtOne) {
    // 100 x 50 x 20 voxels at spacing 1, 1, 4: physical 100 x 50 x 80.
    const Volume volume({100, 50, 20}, {1.0f, 1.0f, 4.0f}, VoxelType::UInt8);
    const glm::vec3 extent = volume.normalizedExtent();
    EXPECT_FLOAT_EQ(extent.x, 1.0f);
    EXPECT_FLOAT_EQ(extent.y, 0.5f);
    EXPECT_FLOAT_EQ(extent.z, 0.8f);
}

TEST(Volume, LobsterExtentFollowsItsSpacing) {
    // lobster.raw: 120 x 120 x 34 at 2.508, 2.700, 2.306: y is the longest side (324 mm).
    const Volume volume({120, 120, 34}, {2.508f, 2.700f, 2.306f}, VoxelType::UInt8);
    const glm::vec3 extent = volume.normalizedExtent();
    EXPECT_FLOAT_EQ(extent.y, 1.0f);
    EXPECT_NEAR(extent.x, 120 * 2.508 / 324.0, 1e-6);
    EXPECT_NEAR(extent.z, 34 * 2.306 / 324.0, 1e-6);
}

TEST(Volume, IndexRunsXFastestThenYThenZ) {
    const Volume volume({4, 3, 2}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
    EXPECT_EQ(volume.index(0, 0, 0), 0u);
    EXPECT_EQ(volume.index(1, 0, 0), 1u);
    EXPECT_EQ(volume.index(0, 1, 0), 4u);
    EXPECT_EQ(volume.index(0, 0, 1), 12u);
    EXPECT_EQ(volume.index(3, 2, 1), 23u);
    EXPECT_EQ(volume.voxelCount(), 24u);
}

TEST(Volume, ValueRangeAndSizesOf16BitData) {
    Volume volume({3, 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt16);
    auto voxels = volume.voxels16();
    voxels[0] = 700;
    voxels[1] = 65535;
    voxels[2] = 12;
    volume.updateValueRange();
    EXPECT_EQ(volume.valueRange().min, 12);
    EXPECT_EQ(volume.valueRange().max, 65535);
    EXPECT_EQ(volume.byteCount(), 6u);
    EXPECT_EQ(volume.at(1, 0, 0), 65535);
    EXPECT_EQ(bitsPerVoxel(volume.type()), 16);
}

TEST(Volume, IsMoveOnly) {
    static_assert(!std::is_copy_constructible_v<Volume>);
    static_assert(std::is_nothrow_move_constructible_v<Volume>);
    Volume source({2, 2, 2}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
    source.voxels8()[7] = 42;
    const Volume moved = std::move(source);
    EXPECT_EQ(moved.at(1, 1, 1), 42);
}

}  // namespace
}  // namespace voxscope::core
