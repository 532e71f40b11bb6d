#include "core/volume/brick_grid.h"

#include <algorithm>
#include <array>
#include <atomic>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

namespace voxscope::core {

namespace {

std::uint64_t nextSerial() {
    static std::atomic<std::uint64_t> serial{0};
    return ++serial;
}

}  // namespace

BrickGrid::BrickGrid(const Volume& volume) : m_serial(nextSerial()), m_scan(scanOf(volume)) {}

std::vector<std::uint8_t> BrickGrid::forwardEmptyDistance(const std::vector<std::uint8_t>& occupied,
                                                          int octant) const {
    // The largest empty cube at a corner b is 1 + the smallest of those at the 7 neighbours
    // ahead of b (b + d, d in {0, 1}^3 less 0, signs from the octant): together with b they
    // cover the cube one larger. Visited from the far corner, so the neighbours come first.
    const glm::ivec3 n = m_scan->brickCount;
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
    const glm::ivec3 n = m_scan->brickCount;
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
