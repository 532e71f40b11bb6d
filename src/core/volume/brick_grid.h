#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "core/base/shader_constants.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"
#include "core/volume/volume_scan.h"

namespace voxscope::core {

/// The volume cut into bricks of kBrickSize^3 voxels, each with the smallest and largest raw
/// value a trilinear sample inside it can read: its own voxels and one more on every side.
/// Brick b covers voxel coordinates [8b - 0.5, 8b + 7.5) on each axis, which is texture
/// coordinates [8b / X, (8b + 8) / X). Built once per volume; what it says about emptiness
/// depends on the transfer function (core/transfer/brick_occupancy.h), which is O(1) a brick to
/// recompute. The ranges are the volume's scan (Volume::scan), shared, never copied.
class BrickGrid {
public:
    static constexpr int kBrickSize = VolumeScan::kBrickSize;  // the shaders' brick walk too

    explicit BrickGrid(const Volume& volume);

    glm::ivec3 brickCount() const { return m_scan->brickCount; }
    /// Different for every grid built (copies share it): what caches of tables derived from
    /// the grid key on, since an address may be reused by the next volume's grid.
    std::uint64_t serial() const { return m_serial; }
    std::size_t index(glm::ivec3 brick) const {
        const glm::ivec3 n = m_scan->brickCount;
        return (std::size_t(brick.z) * n.y + brick.y) * n.x + brick.x;
    }
    ValueRange range(glm::ivec3 brick) const { return m_scan->brickRanges[index(brick)]; }
    const std::vector<ValueRange>& ranges() const { return m_scan->brickRanges; }

    /// Finer ranges for the CPU caster's per-sample test: the volume's trilinear cells grouped by
    /// their lower corner into blocks of kCellBlockSize^3, each with the smallest and largest
    /// voxel those cells read (block c holds the cells with lower corners 4c .. 4c + 3 per axis,
    /// which read voxels 4c .. 4c + 4, clamped to the volume).
    static constexpr int kCellBlockSize = VolumeScan::kCellBlockSize;
    glm::ivec3 cellBlockCount() const { return m_scan->cellBlockCount; }
    const std::vector<ValueRange>& cellBlockRanges() const { return m_scan->cellBlockRanges; }

    /// Per brick, from an occupancy (brickOccupancy), for rays whose steps have the signs of
    /// `octant` (bit 0, 1, 2 set: x, y, z decreasing): 0 for an occupied brick, otherwise the side
    /// d in bricks (capped at kMaxEmptyDistance) of the largest cube of empty bricks with this
    /// brick at its corner, reaching the way such a ray goes. A ray inside the brick may leap to
    /// where it leaves that cube; the nearest occupied brick behind it does not shorten the leap as
    /// it does emptyDistance's. Bricks beyond the grid count as empty.
    std::vector<std::uint8_t> forwardEmptyDistance(const std::vector<std::uint8_t>& occupied,
                                                   int octant) const;
    /// The octant forwardEmptyDistance means for a ray going this way (0 steps count as
    /// increasing: the cube holds the brick's own layer on that axis either way).
    static int octantOf(glm::vec3 direction) {
        return (direction.x < 0.0f ? 1 : 0) | (direction.y < 0.0f ? 2 : 0) |
               (direction.z < 0.0f ? 4 : 0);
    }

    /// Per brick, from an occupancy: 0 for an occupied brick, otherwise the Chebyshev distance
    /// d in bricks (capped at kMaxEmptyDistance) to the nearest occupied one, so every brick
    /// within d - 1 of it on each axis is empty too and a ray inside it may leap to the far
    /// side of that cube of bricks. Bricks beyond the grid count as empty.
    std::vector<std::uint8_t> emptyDistance(const std::vector<std::uint8_t>& occupied) const;
    static constexpr int kMaxEmptyDistance = 255;

private:
    std::uint64_t m_serial;
    std::shared_ptr<const VolumeScan> m_scan;
};

}  // namespace voxscope::core
