#include "core/volume/downsample.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "core/io/raw_loader.h"

namespace voxscope::core {
namespace {

// A volume whose voxel (x, y, z) holds value(x, y, z).
Volume makeVolume(glm::ivec3 dims, glm::vec3 spacing, VoxelType type,
                  const std::function<int(int, int, int)>& value) {
    Volume volume(dims, spacing, type);
    for (int z = 0; z < dims.z; ++z) {
        for (int y = 0; y < dims.y; ++y) {
            for (int x = 0; x < dims.x; ++x) {
                const std::uint64_t i = volume.index(x, y, z);
                if (type == VoxelType::UInt8) {
                    volume.voxels8()[i] = std::uint8_t(value(x, y, z));
                } else {
                    volume.voxels16()[i] = std::uint16_t(value(x, y, z));
                }
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

glm::vec3 physicalExtent(const Volume& volume) {
    return glm::vec3(volume.dims()) * volume.spacing();
}

// A linear ramp averages to its value at the block's centre: the 2x2x2 block of voxel (i, j, k)
// covers x = 2i, 2i + 1 (mean 2i + 0.5), and so on, so 2x + 8y + 32z averages to
// 2 (2i + 0.5) + 8 (2j + 0.5) + 32 (2k + 0.5) = 4i + 16j + 64k + 21, an integer.
TEST(Downsample, HalvingA4Cubed8BitRampGivesTheBlockMeans) {
    const Volume volume = makeVolume({4, 4, 4}, {1.0f, 2.0f, 3.0f}, VoxelType::UInt8,
                                     [](int x, int y, int z) { return 2 * x + 8 * y + 32 * z; });
    const Volume half = downsample(volume, {2, 2, 2});
    ASSERT_EQ(half.dims(), glm::ivec3(2, 2, 2));
    EXPECT_EQ(half.type(), VoxelType::UInt8);
    EXPECT_EQ(half.at(0, 0, 0), 21);  // (0 + 2 + 8 + 10 + 32 + 34 + 40 + 42) / 8
    EXPECT_EQ(half.at(1, 0, 0), 25);
    EXPECT_EQ(half.at(0, 1, 0), 37);
    EXPECT_EQ(half.at(0, 0, 1), 85);
    EXPECT_EQ(half.at(1, 1, 1), 105);  // 4 + 16 + 64 + 21
    EXPECT_EQ(half.valueRange().min, 21);
    EXPECT_EQ(half.valueRange().max, 105);
    EXPECT_EQ(half.spacing(), glm::vec3(2.0f, 4.0f, 6.0f));
    EXPECT_EQ(physicalExtent(half), physicalExtent(volume));
    EXPECT_EQ(half.normalizedExtent(), volume.normalizedExtent());
}

// The same ramp times 500 reaches 63,000: 16-bit values, whose block sums (up to 504,000)
// overflow 16 bits, must come out exact.
TEST(Downsample, HalvingA16BitRampKeepsSixteenBitValues) {
    const Volume volume =
        makeVolume({4, 4, 4}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt16,
                   [](int x, int y, int z) { return 500 * (2 * x + 8 * y + 32 * z); });
    ASSERT_EQ(volume.valueRange().max, 63000);
    const Volume half = downsample(volume, {2, 2, 2});
    EXPECT_EQ(half.type(), VoxelType::UInt16);
    for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < 2; ++j) {
            for (int i = 0; i < 2; ++i) {
                EXPECT_EQ(half.at(i, j, k), 500 * (4 * i + 16 * j + 64 * k + 21))
                    << i << "," << j << "," << k;
            }
        }
    }
    const Volume full = makeVolume({8, 8, 8}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt16,
                                   [](int, int, int) { return 65535; });
    EXPECT_EQ(downsample(full, {4, 4, 4}).at(1, 1, 1), 65535);
}

// Factors per axis: only x halves here, and each new voxel is the mean of one pair.
TEST(Downsample, FactorsApplyPerAxis) {
    const Volume volume = makeVolume({4, 2, 2}, {0.5f, 1.0f, 1.0f}, VoxelType::UInt8,
                                     [](int x, int y, int z) { return 10 * x + 100 * y + z; });
    const Volume copy = downsample(volume, {2, 1, 1});
    ASSERT_EQ(copy.dims(), glm::ivec3(2, 2, 2));
    EXPECT_EQ(copy.at(0, 0, 0), 5);    // (0 + 10) / 2
    EXPECT_EQ(copy.at(1, 1, 1), 126);  // (121 + 131) / 2
    EXPECT_EQ(copy.spacing(), glm::vec3(1.0f, 1.0f, 1.0f));
}

// 5 voxels by 2: blocks {1, 3}, {5, 7} and the lone {100} at the far edge. The spacing grows
// by 5 / 3, not by 2, so the side stays 5 units long.
TEST(Downsample, APartialBlockAtTheEdgeAveragesTheVoxelsItHas) {
    const int values[] = {1, 3, 5, 7, 100};
    const Volume volume = makeVolume({5, 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8,
                                     [&](int x, int, int) { return values[x]; });
    const Volume copy = downsample(volume, {2, 1, 1});
    ASSERT_EQ(copy.dims(), glm::ivec3(3, 1, 1));
    EXPECT_EQ(copy.at(0, 0, 0), 2);
    EXPECT_EQ(copy.at(1, 0, 0), 6);
    EXPECT_EQ(copy.at(2, 0, 0), 100);
    EXPECT_FLOAT_EQ(copy.spacing().x, 5.0f / 3.0f);
    EXPECT_FLOAT_EQ(physicalExtent(copy).x, 5.0f);
}

TEST(Downsample, MeansRoundToTheNearestHalvesUp) {
    const int values[] = {0, 1, 0, 0, 1, 1, 2, 2, 1};
    const Volume volume = makeVolume({9, 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8,
                                     [&](int x, int, int) { return values[x]; });
    const Volume byTwo = downsample(volume, {2, 1, 1});
    EXPECT_EQ(byTwo.at(0, 0, 0), 1);  // 0.5 rounds up
    EXPECT_EQ(byTwo.at(1, 0, 0), 0);  // 0
    const Volume byThree = downsample(volume, {3, 1, 1});
    EXPECT_EQ(byThree.at(0, 0, 0), 0);  // 1/3
    EXPECT_EQ(byThree.at(1, 0, 0), 1);  // 2/3
    EXPECT_EQ(byThree.at(2, 0, 0), 2);  // 5/3
}

TEST(Downsample, FactorOneIsAnExactCopy) {
    const Volume volume = makeVolume({3, 2, 2}, {1.0f, 2.0f, 3.0f}, VoxelType::UInt16,
                                     [](int x, int y, int z) { return 7 * x + 1000 * y + 9 * z; });
    const Volume copy = downsample(volume, {1, 1, 1});
    ASSERT_EQ(copy.dims(), volume.dims());
    EXPECT_EQ(copy.spacing(), volume.spacing());
    for (std::uint64_t i = 0; i < volume.voxelCount(); ++i) {
        EXPECT_EQ(copy.voxels16()[i], volume.voxels16()[i]);
    }
}

// The copy's 5 z-slices (10 / 2): one call before each, 0, 0.2, ..., 0.8, then 1 at the end;
// the copy is the same as without a progress callback.
TEST(Downsample, ReportsProgressOncePerSliceOfTheCopyEndingAtOne) {
    const Volume volume = makeVolume({6, 4, 10}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8,
                                     [](int x, int y, int z) { return x + 6 * y + 24 * z; });
    std::vector<double> fractions;
    const Volume copy = downsample(volume, {2, 2, 2}, [&](double fraction) {
        fractions.push_back(fraction);
        return true;
    });
    EXPECT_THAT(fractions, testing::ElementsAre(0.0, 0.2, 0.4, 0.6, 0.8, 1.0));
    const Volume plain = downsample(volume, {2, 2, 2});
    ASSERT_EQ(copy.dims(), plain.dims());
    for (std::uint64_t i = 0; i < plain.voxelCount(); ++i) {
        EXPECT_EQ(copy.voxels8()[i], plain.voxels8()[i]) << i;
    }
}

// A false from the callback stops before the next slice, as a cancelled load does.
TEST(Downsample, AFalseFromTheProgressCallbackCancels) {
    const Volume volume = makeVolume({4, 4, 8}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt16,
                                     [](int x, int, int) { return 100 * x; });
    int calls = 0;
    const auto cancelAtTheThirdSlice = [&](double) { return ++calls < 3; };
    EXPECT_THROW(downsample(volume, {1, 1, 1}, cancelAtTheThirdSlice), LoadCancelled);
    EXPECT_EQ(calls, 3);
}

TEST(DownsampleFactors, TheSmallestPerAxisFactorsThatFitTheSideLimit) {
    const glm::ivec3 pancreas{512, 512, 134};
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {2048, std::nullopt}),
              glm::ivec3(1));
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {512, std::nullopt}),
              glm::ivec3(1));
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {511, std::nullopt}),
              glm::ivec3(2, 2, 1));
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {256, std::nullopt}),
              glm::ivec3(2, 2, 1));
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {100, std::nullopt}),
              glm::ivec3(6, 6, 2));  // 86 x 86 x 67
    EXPECT_TRUE(fitsBudget(pancreas, VoxelType::UInt16, {512, std::nullopt}));
    EXPECT_FALSE(fitsBudget(pancreas, VoxelType::UInt16, {511, std::nullopt}));
    EXPECT_EQ(downsampledDims(pancreas, {2, 2, 1}), glm::ivec3(256, 256, 134));
}

TEST(DownsampleFactors, AMemoryBudgetShrinksTheLongestAxisFirst) {
    // 512 x 512 x 134 x 2 bytes = 70,254,592. Half of it: x halves first (x before y on a
    // tie), and 256 x 512 x 134 x 2 is exactly half.
    const glm::ivec3 pancreas{512, 512, 134};
    const std::uint64_t bytes = 512ull * 512 * 134 * 2;
    EXPECT_TRUE(fitsBudget(pancreas, VoxelType::UInt16, {2048, bytes}));
    EXPECT_FALSE(fitsBudget(pancreas, VoxelType::UInt16, {2048, bytes - 1}));
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {2048, bytes}), glm::ivec3(1));
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {2048, bytes / 2}),
              glm::ivec3(2, 1, 1));
    // A quarter: then y halves too.
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt16, {2048, bytes / 4}),
              glm::ivec3(2, 2, 1));
    // The same byte budget holds twice the 8-bit voxels.
    EXPECT_EQ(downsampleFactorsToFit(pancreas, VoxelType::UInt8, {2048, bytes / 4}),
              glm::ivec3(2, 1, 1));
    // Whatever the budget, the result fits when anything can.
    for (const std::uint64_t budget : {1000000ull, 12345ull, 64ull, 2ull}) {
        const glm::ivec3 factors =
            downsampleFactorsToFit(pancreas, VoxelType::UInt16, {300, budget});
        EXPECT_TRUE(
            fitsBudget(downsampledDims(pancreas, factors), VoxelType::UInt16, {300, budget}))
            << budget;
    }
    // Less than one voxel: nothing fits, and the factors stop at one voxel.
    const glm::ivec3 factors = downsampleFactorsToFit(pancreas, VoxelType::UInt16, {2048, 1});
    EXPECT_EQ(downsampledDims(pancreas, factors), glm::ivec3(1));
    EXPECT_FALSE(fitsBudget(glm::ivec3(1), VoxelType::UInt16, {2048, 1}));
}

TEST(DownsampleFactors, FormatsForTheUser) {
    EXPECT_EQ(formatFactors({2, 2, 2}), "2x");
    EXPECT_EQ(formatFactors({2, 2, 1}), "2x2x1");
    EXPECT_EQ(formatDims({512, 512, 134}), "512x512x134");
}

}  // namespace
}  // namespace voxscope::core
