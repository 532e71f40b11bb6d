#include "core/transfer/transfer_peaks.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace voxscope::core {

double peakWeight(const TransferPeak& peak, double x) {
    const double standardScore = (x - peak.centre) / peak.width;
    return std::exp(-0.5 * standardScore * standardScore);
}

TransferFunction applyPeaks(const TransferFunction& base, const TransferPeaks& peaks,
                            DataRange range) {
    TransferFunction function = base;
    for (const TransferPeak& peak : peaks) {
        for (int i = 0; i < kTransferEntryCount; ++i) {
            const double x =
                range.low + (range.high - range.low) * i / double(kTransferEntryCount - 1);
            const float weight = float(peakWeight(peak, x));
            const glm::vec4 entry = function.entry(i);
            function.setEntry(i,
                              glm::vec4(glm::mix(glm::vec3(entry), glm::vec3(peak.colour), weight),
                                        std::max(entry.a, peak.colour.a * weight)));
        }
    }
    return function;
}

}  // namespace voxscope::core
