#pragma once

#include <cstdint>

namespace voxscope::core {

/// Smallest and largest voxel value actually present, in raw voxel units.
struct ValueRange {
    std::uint16_t min = 0;
    std::uint16_t max = 0;

    friend bool operator==(const ValueRange&, const ValueRange&) = default;
};

}  // namespace voxscope::core
