#include "core/volume/brick_grid.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>
#include <span>

namespace voxscope::core {

namespace {

template <class Voxel>
ValueRange rangeOver(const Volume& volume, std::span<const Voxel> voxels, glm::ivec3 low,
                     glm::ivec3 high) {
    Voxel lowest = voxels[volume.index(low.x, low.y, low.z)], highest = lowest;
    for (int z = low.z; z <= high.z; ++z) {
        for (int y = low.y; y <= high.y; ++y) {
            const std::size_t row = volume.index(0, y, z);
            for (int x = low.x; x <= high.x; ++x) {
                lowest = std::min(lowest, voxels[row + std::size_t(x)]);
                highest = std::max(highest, voxels[row + std::size_t(x)]);
            }
        }
    }
    return {lowest, highest};
}

std::uint64_t nextSerial() {
    static std::atomic<std::uint64_t> serial{0};
    return ++serial;
}

}  // namespace

BrickGrid::BrickGrid(const Volume& volume)
    : m_serial(nextSerial()),
      m_count((volume.dims() + kBrickSize - 1) / kBrickSize),
      m_ranges(std::size_t(m_count.x) * m_count.y * m_count.z),
      m_cellBlockCount((volume.dims() + kCellBlockSize - 1) / kCellBlockSize),
      m_cellBlockRanges(std::size_t(m_cellBlockCount.x) * m_cellBlockCount.y * m_cellBlockCount.z) {
    const glm::ivec3 last = volume.dims() - 1;
    for (int bz = 0; bz < m_count.z; ++bz) {
        for (int by = 0; by < m_count.y; ++by) {
            for (int bx = 0; bx < m_count.x; ++bx) {
                const glm::ivec3 brick{bx, by, bz};
                // One voxel beyond each side: trilinear filtering reads floor(p) and floor(p) + 1.
                const glm::ivec3 low = glm::max(brick * kBrickSize - 1, glm::ivec3(0));
                const glm::ivec3 high = glm::min(brick * kBrickSize + kBrickSize, last);
                m_ranges[index(brick)] = volume.visitVoxels(
                    [&](auto voxels) { return rangeOver(volume, voxels, low, high); });
            }
        }
    }
    const glm::ivec3 blocks = m_cellBlockCount;
    std::size_t block = 0;
    for (int bz = 0; bz < blocks.z; ++bz) {
        for (int by = 0; by < blocks.y; ++by) {
            for (int bx = 0; bx < blocks.x; ++bx, ++block) {
                const glm::ivec3 low = glm::ivec3(bx, by, bz) * kCellBlockSize;
                const glm::ivec3 high = glm::min(low + kCellBlockSize, last);
                m_cellBlockRanges[block] = volume.visitVoxels(
                    [&](auto voxels) { return rangeOver(volume, voxels, low, high); });
            }
        }
    }
}

std::vector<std::uint8_t> BrickGrid::occupancy(const TransferFunction& function,
                                               ValueDomain domain) const {
    // visible[i] = how many of entries 0..i-1 have opacity > 0, so a range of entries is
    // checked with one subtraction.
    std::array<int, kTransferEntryCount + 1> visible{};
    for (int i = 0; i < kTransferEntryCount; ++i) {
        visible[i + 1] = visible[i] + (function.entry(i).a > 0.0f ? 1 : 0);
    }
    const auto entryBelow = [&](float value) {
        const float position = std::clamp(domain.entryPosition(value), 0.0f, 255.0f);
        return int(std::floor(position));
    };
    std::vector<std::uint8_t> occupied(m_ranges.size());
    for (std::size_t i = 0; i < m_ranges.size(); ++i) {
        // A linear lookup between the range's ends reads entries floor(p_min) to floor(p_max)+1.
        const int first = entryBelow(m_ranges[i].min);
        const int last = std::min(entryBelow(m_ranges[i].max) + 1, kTransferEntryCount - 1);
        occupied[i] = visible[last + 1] - visible[first] > 0 ? 1 : 0;
    }
    return occupied;
}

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
