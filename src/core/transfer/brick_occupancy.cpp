#include "core/transfer/brick_occupancy.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace voxscope::core {

std::vector<std::uint8_t> brickOccupancy(const BrickGrid& grid, const TransferFunction& function,
                                         ValueDomain domain) {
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
    std::vector<std::uint8_t> occupied(grid.ranges().size());
    for (std::size_t i = 0; i < grid.ranges().size(); ++i) {
        // A linear lookup between the range's ends reads entries floor(p_min) to floor(p_max)+1.
        const int first = entryBelow(grid.ranges()[i].min);
        const int last = std::min(entryBelow(grid.ranges()[i].max) + 1, kTransferEntryCount - 1);
        occupied[i] = visible[last + 1] - visible[first] > 0 ? 1 : 0;
    }
    return occupied;
}

}  // namespace voxscope::core
