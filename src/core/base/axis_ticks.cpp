#include "core/base/axis_ticks.h"

#include <cmath>

namespace voxscope::core {

std::vector<double> axisTicks(double low, double high, int maxTicks) {
    if (!(high > low) || !std::isfinite(low) || !std::isfinite(high) || maxTicks < 1) {
        return {};
    }
    // 10 times the power of ten below range / maxTicks always fits; a finer step may.
    const double magnitude = std::pow(10.0, std::floor(std::log10((high - low) / maxTicks)));
    double step = 10.0 * magnitude;
    for (double factor : {1.0, 2.0, 5.0}) {
        if (std::floor(high / (factor * magnitude)) - std::ceil(low / (factor * magnitude)) + 1 <=
            maxTicks) {
            step = factor * magnitude;
            break;
        }
    }
    std::vector<double> ticks;
    for (double k = std::ceil(low / step); k * step <= high; k += 1.0) {
        ticks.push_back(k * step == 0.0 ? 0.0 : k * step);  // no -0
    }
    return ticks;
}

}  // namespace voxscope::core
