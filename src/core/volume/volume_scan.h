#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

#include "core/base/shader_constants.h"
#include "core/base/voxel_memory.h"
#include "core/volume/value_range.h"

namespace voxscope::core {

/// What one pass over a volume's voxels gathers, so that nothing after the load reads them all
/// again: how many voxels hold each raw value (the value range, and the histogram over any
/// domain, follow from these counts alone), and the value ranges of the bricks and cell blocks
/// that BrickGrid serves. Volume::updateValueRange runs it and keeps the result.
struct VolumeScan {
    static constexpr int kBrickSize = shader::kBrickSize;
    static constexpr int kCellBlockSize = 4;

    /// Voxels per raw value: 256 entries for 8-bit volumes, 65536 for 16-bit ones.
    std::vector<std::uint64_t> valueCounts;
    /// Bricks of kBrickSize^3, x fastest: the smallest and largest value a trilinear sample
    /// inside brick b can read, voxels kBrickSize b - 1 .. kBrickSize b + kBrickSize per axis
    /// (clamped to the volume).
    glm::ivec3 brickCount{0};
    std::vector<ValueRange> brickRanges;
    /// Cell blocks of kCellBlockSize^3, x fastest: the range of voxels kCellBlockSize c ..
    /// kCellBlockSize c + kCellBlockSize per axis, which the cells with lower corners in block c
    /// read.
    glm::ivec3 cellBlockCount{0};
    std::vector<ValueRange> cellBlockRanges;
    VoxelBytes held;  // byteCount(), once the scan is made

    /// The smallest and largest value with a voxel, `leftOut` (a no-data value) aside; {0, 0}
    /// where no voxel holds another value.
    ValueRange valueRange(std::optional<std::uint16_t> leftOut = std::nullopt) const;
    /// Host bytes the counts and ranges hold.
    std::uint64_t byteCount() const;
};

/// One pass over voxels of `dims` (x fastest, then y, then z; Volume's order), z slabs in
/// parallel (TBB); each voxel is read once, and the two slices around a slab's border once more
/// for its bricks' reach. Volume::updateValueRange and core::scanVolume call it.
VolumeScan scanVoxels(std::span<const std::uint8_t> voxels, glm::ivec3 dims);
VolumeScan scanVoxels(std::span<const std::uint16_t> voxels, glm::ivec3 dims);

}  // namespace voxscope::core
