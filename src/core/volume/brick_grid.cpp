#include "core/volume/brick_grid.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>
#include <span>

#include <tbb/parallel_for.h>

namespace voxscope::core {

namespace {

// The voxels block b of `size` reads along one axis of n voxels: [size b + lowReach,
// size b + size - 1 + highReach], clamped to the volume.
struct Reach {
    int size, lowReach, highReach;
    int first(int b) const { return std::max(size * b + lowReach, 0); }
    int last(int b, int n) const { return std::min(size * b + size - 1 + highReach, n - 1); }
};

ValueRange merged(ValueRange a, ValueRange b) {
    return {std::min(a.min, b.min), std::max(a.max, b.max)};
}

// Per block of reach.size^3 voxels (ceil(dims / size) of them, x fastest), the smallest and
// largest voxel it reaches on each axis. Separable: blocks along x per row, then along y per
// slice, then along z, so each voxel is read about once; slices in parallel.
template <class Voxel>
std::vector<ValueRange> blockRanges(const Volume& volume, std::span<const Voxel> voxels,
                                    Reach reach) {
    const glm::ivec3 dims = volume.dims();
    const glm::ivec3 count = (dims + reach.size - 1) / reach.size;
    // Along x and y, per z slice: count.x * count.y ranges a slice.
    std::vector<ValueRange> slices(std::size_t(dims.z) * count.y * count.x);
    tbb::parallel_for(0, dims.z, [&](int z) {
        std::vector<ValueRange> rows(std::size_t(dims.y) * count.x);
        for (int y = 0; y < dims.y; ++y) {
            const Voxel* row = voxels.data() + volume.index(0, y, z);
            for (int bx = 0; bx < count.x; ++bx) {
                Voxel low = row[reach.first(bx)], high = low;
                for (int x = reach.first(bx) + 1; x <= reach.last(bx, dims.x); ++x) {
                    low = std::min(low, row[x]);
                    high = std::max(high, row[x]);
                }
                rows[std::size_t(y) * count.x + bx] = {low, high};
            }
        }
        ValueRange* slice = slices.data() + std::size_t(z) * count.y * count.x;
        for (int by = 0; by < count.y; ++by) {
            for (int bx = 0; bx < count.x; ++bx) {
                ValueRange range = rows[std::size_t(reach.first(by)) * count.x + bx];
                for (int y = reach.first(by) + 1; y <= reach.last(by, dims.y); ++y) {
                    range = merged(range, rows[std::size_t(y) * count.x + bx]);
                }
                slice[std::size_t(by) * count.x + bx] = range;
            }
        }
    });
    const std::size_t perSlice = std::size_t(count.y) * count.x;
    std::vector<ValueRange> ranges(std::size_t(count.z) * perSlice);
    tbb::parallel_for(0, count.z, [&](int bz) {
        for (std::size_t i = 0; i < perSlice; ++i) {
            ValueRange range = slices[std::size_t(reach.first(bz)) * perSlice + i];
            for (int z = reach.first(bz) + 1; z <= reach.last(bz, dims.z); ++z) {
                range = merged(range, slices[std::size_t(z) * perSlice + i]);
            }
            ranges[std::size_t(bz) * perSlice + i] = range;
        }
    });
    return ranges;
}

std::vector<ValueRange> blockRanges(const Volume& volume, Reach reach) {
    return volume.visitVoxels([&](auto voxels) { return blockRanges(volume, voxels, reach); });
}

std::uint64_t nextSerial() {
    static std::atomic<std::uint64_t> serial{0};
    return ++serial;
}

}  // namespace

BrickGrid::BrickGrid(const Volume& volume)
    : m_serial(nextSerial()),
      m_count((volume.dims() + kBrickSize - 1) / kBrickSize),
      // One voxel beyond each side: trilinear filtering reads floor(p) and floor(p) + 1.
      m_ranges(blockRanges(volume, {kBrickSize, -1, 1})),
      m_cellBlockCount((volume.dims() + kCellBlockSize - 1) / kCellBlockSize),
      // A cell reads its lower corner and the voxel after it on each axis.
      m_cellBlockRanges(blockRanges(volume, {kCellBlockSize, 0, 1})) {}

std::vector<std::uint8_t> BrickGrid::forwardEmptyDistance(const std::vector<std::uint8_t>& occupied,
                                                          int octant) const {
    // The largest empty cube at a corner b is 1 + the smallest of those at the 7 neighbours
    // ahead of b (b + d, d in {0, 1}^3 less 0, signs from the octant): together with b they
    // cover the cube one larger. Visited from the far corner, so the neighbours come first.
    const glm::ivec3 n = m_count;
    const glm::ivec3 sign((octant & 1) ? -1 : 1, (octant & 2) ? -1 : 1, (octant & 4) ? -1 : 1);
    std::vector<std::uint8_t> size(occupied.size());
    const auto sizeAt = [&](glm::ivec3 b) {
        const bool inside =
            glm::all(glm::greaterThanEqual(b, glm::ivec3(0))) && glm::all(glm::lessThan(b, n));
        return inside ? int(size[index(b)]) : kMaxEmptyDistance;
    };
    const auto along = [&](int i, int axis) { return sign[axis] > 0 ? n[axis] - 1 - i : i; };
    for (int iz = 0; iz < n.z; ++iz) {
        for (int iy = 0; iy < n.y; ++iy) {
            for (int ix = 0; ix < n.x; ++ix) {
                const glm::ivec3 b(along(ix, 0), along(iy, 1), along(iz, 2));
                const std::size_t i = index(b);
                if (occupied[i]) {
                    size[i] = 0;
                    continue;
                }
                int smallest = kMaxEmptyDistance;
                for (int d = 1; d < 8; ++d) {
                    const glm::ivec3 ahead(d & 1, (d >> 1) & 1, (d >> 2) & 1);
                    smallest = std::min(smallest, sizeAt(b + ahead * sign));
                }
                size[i] = std::uint8_t(std::min(smallest + 1, kMaxEmptyDistance));
            }
        }
    }
    return size;
}

std::vector<std::uint8_t> BrickGrid::emptyDistance(
    const std::vector<std::uint8_t>& occupied) const {
    // A chamfer transform with unit weights over all 26 neighbours is exact for the Chebyshev
    // distance: one pass forwards (neighbours already visited: lower z, or same z and lower y,
    // ...), one backwards. A few tens of thousands of bricks: well under a millisecond.
    std::vector<int> distance(occupied.size());
    for (std::size_t i = 0; i < occupied.size(); ++i) {
        distance[i] = occupied[i] ? 0 : kMaxEmptyDistance;
    }
    const glm::ivec3 n = m_count;
    const auto relax = [&](glm::ivec3 b, int direction) {
        int& here = distance[index(b)];
        for (int dz = -1; dz <= 1; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const glm::ivec3 d(dx, dy, dz);
                    // The neighbours this pass has visited already.
                    const int order = dz != 0 ? dz : (dy != 0 ? dy : dx);
                    if (order != -direction) {
                        continue;
                    }
                    const glm::ivec3 neighbour = b + d;
                    if (glm::any(glm::lessThan(neighbour, glm::ivec3(0))) ||
                        glm::any(glm::greaterThanEqual(neighbour, n))) {
                        continue;
                    }
                    here = std::min(here, distance[index(neighbour)] + 1);
                }
            }
        }
    };
    for (int z = 0; z < n.z; ++z) {
        for (int y = 0; y < n.y; ++y) {
            for (int x = 0; x < n.x; ++x) {
                relax({x, y, z}, +1);
            }
        }
    }
    for (int z = n.z - 1; z >= 0; --z) {
        for (int y = n.y - 1; y >= 0; --y) {
            for (int x = n.x - 1; x >= 0; --x) {
                relax({x, y, z}, -1);
            }
        }
    }
    return {distance.begin(), distance.end()};
}

}  // namespace voxscope::core
