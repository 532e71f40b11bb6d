#pragma once

#include <glm/vec4.hpp>
#include <vector>

#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

/// A Gaussian peak laid over a transfer function's entries (a Ctrl+click adds one),
/// kept as an object so that it can be dragged and removed after it was added.
struct TransferPeak {
    double centre = 0.0;     // data units
    double width = 1.0;      // the Gaussian's standard deviation, data units, > 0
    glm::vec4 colour{1.0f};  // rgb, and in a: the opacity at the centre
    bool operator==(const TransferPeak&) const = default;
};

using TransferPeaks = std::vector<TransferPeak>;

/// The smallest width a peak keeps (a fraction of the range), so that a drag or the wheel
/// never shrinks it below what one entry can show.
constexpr double kMinPeakWidthFraction = 0.5 / (kTransferEntryCount - 1);

/// The Gaussian's weight of `peak` at data value x: 1 at the centre, exp(-1/2) one width away.
double peakWeight(const TransferPeak& peak, double x);

/// `base` with each peak applied in turn over the data-unit range its entries cover: at entry
/// i (value x_i) the colour moves towards the peak's by the weight there, and the opacity
/// becomes the larger of its own and the peak's opacity times the weight. What the renderers,
/// the slices and a saved file get; with no peaks, `base` itself.
TransferFunction applyPeaks(const TransferFunction& base, const TransferPeaks& peaks,
                            DataRange range);

}  // namespace voxscope::core
