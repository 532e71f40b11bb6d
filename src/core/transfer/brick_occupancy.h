#pragma once

#include <cstdint>
#include <vector>

#include "core/transfer/transfer_function.h"
#include "core/volume/brick_grid.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

/// Per brick of the grid: 1 where some value the brick holds meets an entry with opacity > 0
/// under a linear lookup, 0 for a brick the ray marcher may leap over without changing the
/// picture. O(1) a brick, so it is recomputed for every transfer function.
std::vector<std::uint8_t> brickOccupancy(const BrickGrid& grid, const TransferFunction& function,
                                         ValueDomain domain);

}  // namespace voxscope::core
