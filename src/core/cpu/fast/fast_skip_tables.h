#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "core/cpu/fast/fast_simd.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

class BrickGrid;

/// What the fast caster's leaps and lane skips read: derived from the brick grid and which
/// values the transfer function shows, so a camera move, the common case between frames,
/// changes none of it.
struct SkipTables {
    std::vector<std::uint8_t> emptyDistance;  // BrickGrid::emptyDistance: back to front
    std::array<std::vector<std::uint8_t>, 8> forwardEmptyDistance;  // per octant: front to back
    std::vector<std::uint8_t> visibleCellBlocks;                    // simd::Voxels's
    // The bricks of the smallest box around every occupied one; low > high where none is.
    glm::ivec3 occupiedLow{0};
    glm::ivec3 occupiedHigh{-1};
};

/// The tables for a grid under a function, its domain and the caster's table of it (`lanes`,
/// built at `stepVoxels`): from a cache of the last few when the grid (by serial), the
/// function's opacities, the domain and the step are those of one of them, else built and kept.
std::shared_ptr<const SkipTables> skipTablesFor(const BrickGrid& grid,
                                                const TransferFunction& function,
                                                ValueDomain domain, float stepVoxels,
                                                const simd::Table& lanes);

}  // namespace voxscope::core
