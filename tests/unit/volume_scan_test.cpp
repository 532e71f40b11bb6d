// The one pass over a volume (scanVolume) against the definitions it replaces, each written
// here as the plainest loop over every voxel: the value range, the histogram's nearest-entry
// bins, and each brick's and cell block's range over the voxels its reach covers.
#include "core/volume/volume_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <glm/common.hpp>

#include "core/volume/brick_grid.h"
#include "core/volume/histogram.h"
#include "core/volume/volume.h"

namespace voxscope::core {
namespace {

// A fixed pseudo-random fill (a 32-bit LCG), masked to `mask`, so that neighbouring bricks hold
// different ranges.
Volume noiseVolume(glm::ivec3 dims, VoxelType type, std::uint32_t mask) {
    Volume volume(dims, glm::vec3(1.0f), type);
    std::uint32_t state = 12345u;
    for (std::uint64_t i = 0; i < volume.voxelCount(); ++i) {
        state = state * 1664525u + 1013904223u;
        const std::uint32_t value = (state >> 8) & mask;
        if (type == VoxelType::UInt8) {
            volume.voxels8()[i] = std::uint8_t(value);
        } else {
            volume.voxels16()[i] = std::uint16_t(value);
        }
    }
    volume.updateValueRange();
    return volume;
}

// The range of the voxels in the box [low, high] (inclusive, clamped to the volume).
ValueRange boxRange(const Volume& volume, glm::ivec3 low, glm::ivec3 high) {
    low = glm::max(low, glm::ivec3(0));
    high = glm::min(high, volume.dims() - 1);
    ValueRange range{65535, 0};
    for (int z = low.z; z <= high.z; ++z) {
        for (int y = low.y; y <= high.y; ++y) {
            for (int x = low.x; x <= high.x; ++x) {
                range.min = std::min(range.min, volume.at(x, y, z));
                range.max = std::max(range.max, volume.at(x, y, z));
            }
        }
    }
    return range;
}

// Each block b of `size` voxels a side holds the range of voxels size b + low .. size b + size - 1
// + high per axis.
void expectBlocks(const Volume& volume, const std::vector<ValueRange>& ranges, glm::ivec3 count,
                  int size, int low, int high) {
    ASSERT_EQ(count, (volume.dims() + size - 1) / size);
    ASSERT_EQ(ranges.size(), std::size_t(count.x) * count.y * count.z);
    for (int z = 0; z < count.z; ++z) {
        for (int y = 0; y < count.y; ++y) {
            for (int x = 0; x < count.x; ++x) {
                const glm::ivec3 block(x, y, z);
                ASSERT_EQ(ranges[(std::size_t(z) * count.y + y) * count.x + x],
                          boxRange(volume, size * block + low, size * block + size - 1 + high))
                    << "block " << x << " " << y << " " << z << " of size " << size;
            }
        }
    }
}

void expectBlockRanges(const Volume& volume, const VolumeScan& scan) {
    // Bricks reach one voxel into each neighbour; a cell block's cells read one voxel past it.
    expectBlocks(volume, scan.brickRanges, scan.brickCount, 8, -1, 1);
    expectBlocks(volume, scan.cellBlockRanges, scan.cellBlockCount, 4, 0, 1);
}

void expectCountsAndRange(const Volume& volume, const VolumeScan& scan) {
    std::vector<std::uint64_t> counts(volume.type() == VoxelType::UInt8 ? 256 : 65536, 0);
    ValueRange range{65535, 0};
    for (std::uint64_t i = 0; i < volume.voxelCount(); ++i) {
        const std::uint16_t value =
            volume.visitVoxels([&](auto voxels) { return std::uint16_t(voxels[i]); });
        ++counts[value];
        range.min = std::min(range.min, value);
        range.max = std::max(range.max, value);
    }
    EXPECT_EQ(scan.valueCounts, counts);
    EXPECT_EQ(scan.valueRange(), range);
    EXPECT_EQ(volume.valueRange(), range);
}

// Bin of every voxel by ValueDomain::nearestEntry, outside values kept in the end bins or left
// out, as histogram.h defines them.
std::array<std::uint64_t, kTransferEntryCount> binsOneByOne(const Volume& volume,
                                                            ValueDomain domain,
                                                            OutsideValues outside) {
    std::array<std::uint64_t, kTransferEntryCount> bins{};
    for (std::uint64_t i = 0; i < volume.voxelCount(); ++i) {
        const float value = volume.visitVoxels([&](auto voxels) { return float(voxels[i]); });
        const float position = domain.entryPosition(value);
        if (outside == OutsideValues::Skip &&
            (position <= -0.5f || position >= kTransferEntryCount - 0.5f)) {
            continue;
        }
        ++bins[std::size_t(domain.nearestEntry(value))];
    }
    return bins;
}

struct ScanCase {
    glm::ivec3 dims;
    VoxelType type;
    std::uint32_t mask;
};

class VolumeScanOf : public testing::TestWithParam<ScanCase> {};

TEST_P(VolumeScanOf, GivesTheRangeCountsAndBlockRangesOfSeparatePasses) {
    const Volume volume = noiseVolume(GetParam().dims, GetParam().type, GetParam().mask);
    ASSERT_NE(volume.scan(), nullptr);
    expectCountsAndRange(volume, *volume.scan());
    expectBlockRanges(volume, *volume.scan());
    const BrickGrid grid(volume);
    EXPECT_EQ(&grid.ranges(), &volume.scan()->brickRanges);  // shared, not copied
}

TEST_P(VolumeScanOf, HistogramsFromTheCountsMatchVoxelByVoxelBins) {
    const Volume volume = noiseVolume(GetParam().dims, GetParam().type, GetParam().mask);
    const ValueDomain whole = defaultValueDomain(volume);
    EXPECT_EQ(computeHistogram(volume, whole).counts,
              binsOneByOne(volume, whole, OutsideValues::ClampToEnds));
    // A zoomed domain over the middle third of the range: values either side are clamped into
    // the end bins or skipped.
    const float third = (whole.high - whole.low) / 3.0f;
    const ValueDomain zoomed{whole.low + third, whole.high - third};
    for (const OutsideValues outside : {OutsideValues::ClampToEnds, OutsideValues::Skip}) {
        EXPECT_EQ(computeHistogram(volume, zoomed, outside).counts,
                  binsOneByOne(volume, zoomed, outside));
    }
}

// Odd sizes, sizes on brick and cell-block edges, a single voxel, a single row, and one deep
// enough (65 slices, 9 brick layers) that the pass splits it into several slabs.
INSTANTIATE_TEST_SUITE_P(Sizes, VolumeScanOf,
                         testing::Values(ScanCase{{1, 1, 1}, VoxelType::UInt8, 0xFF},
                                         ScanCase{{8, 8, 8}, VoxelType::UInt8, 0xFF},
                                         ScanCase{{16, 16, 16}, VoxelType::UInt16, 0xFFFF},
                                         ScanCase{{17, 9, 23}, VoxelType::UInt16, 0x0FFF},
                                         ScanCase{{33, 1, 1}, VoxelType::UInt8, 0xFF},
                                         ScanCase{{5, 12, 65}, VoxelType::UInt8, 0x3F},
                                         ScanCase{{9, 17, 65}, VoxelType::UInt16, 0xFFFF},
                                         ScanCase{{4, 4, 41}, VoxelType::UInt16, 0x00FF}));

TEST(VolumeScan, ConstantVolumeHasOneValueAndFlatRanges) {
    // 10 x 3 x 7 voxels of 300: one count of 210, every brick and block exactly [300, 300].
    Volume volume({10, 3, 7}, glm::vec3(1.0f), VoxelType::UInt16);
    std::fill(volume.voxels16().begin(), volume.voxels16().end(), std::uint16_t(300));
    volume.updateValueRange();
    const VolumeScan& scan = *volume.scan();
    EXPECT_EQ(scan.valueCounts[300], 210u);
    EXPECT_EQ(scan.valueRange(), (ValueRange{300, 300}));
    EXPECT_EQ(scan.brickCount, glm::ivec3(2, 1, 1));
    EXPECT_EQ(scan.cellBlockCount, glm::ivec3(3, 1, 2));
    for (const ValueRange range : scan.cellBlockRanges) {
        EXPECT_EQ(range, (ValueRange{300, 300}));
    }
    // 65536 counts of 8 bytes, 2 bricks and 6 blocks of 4 bytes.
    EXPECT_EQ(scan.byteCount(), 65536u * 8u + 8u * 4u);
}

}  // namespace
}  // namespace voxscope::core
