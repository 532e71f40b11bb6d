#pragma once

#include <vector>

namespace voxscope::core {

/// Values for the labelled ticks of an axis over [low, high]: multiples of 1, 2 or 5 times a
/// power of ten, the finest such step that gives at most maxTicks of them inside the range
/// (Heckbert's "nice numbers" for graph labels). Empty when the range is empty or not finite.
std::vector<double> axisTicks(double low, double high, int maxTicks);

}  // namespace voxscope::core
