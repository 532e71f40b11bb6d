#include "core/transfer/auto_transfer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <vector>

#include "core/volume/value_domain.h"
#include "core/volume/volume.h"

namespace voxscope::core {

namespace {

constexpr int kBins = kTransferEntryCount;
// Half-width, in bins, of the box filter that smooths the histogram before the valley search,
// so that one empty bin of a comb-like histogram (rescaled integer data) is not taken for the
// valley. Wider hides an object within a few bins of the background: Shepp-Logan's brain (20)
// five bins above its air at 16 bits.
constexpr int kSmoothingRadius = 1;

// The colours at the valley, the median and the high percentile.
constexpr glm::vec3 kValleyColor{0.45f, 0.08f, 0.05f};
constexpr glm::vec3 kMedianColor{0.95f, 0.55f, 0.25f};
constexpr glm::vec3 kHighColor{1.0f, 0.96f, 0.9f};

using Counts = std::array<std::uint64_t, kBins>;

// Otsu's threshold: the last bin of the low class that maximises the between-class variance.
// Where a range of thresholds ties (empty bins between two classes) the middle one is taken,
// so that the threshold lies between the classes rather than against one of them. -1 when the
// voxels fill fewer than two bins: nothing to split.
int otsuThreshold(const Counts& counts) {
    double total = 0.0, weightedTotal = 0.0;
    for (int bin = 0; bin < kBins; ++bin) {
        total += double(counts[bin]);
        weightedTotal += double(bin) * double(counts[bin]);
    }
    double lowCount = 0.0, lowWeighted = 0.0, best = -1.0;
    int firstBest = -1, lastBest = -1;
    for (int bin = 0; bin + 1 < kBins; ++bin) {
        lowCount += double(counts[bin]);
        lowWeighted += double(bin) * double(counts[bin]);
        const double highCount = total - lowCount;
        if (lowCount == 0.0 || highCount == 0.0) {
            continue;
        }
        const double meanDifference =
            lowWeighted / lowCount - (weightedTotal - lowWeighted) / highCount;
        const double variance = lowCount * highCount * meanDifference * meanDifference;
        if (variance > best) {
            best = variance;
            firstBest = lastBest = bin;
        } else if (variance == best) {
            lastBest = bin;
        }
    }
    return (firstBest + lastBest) / 2;
}

std::array<double, kBins> smoothed(const Counts& counts) {
    std::array<double, kBins> result{};
    for (int bin = 0; bin < kBins; ++bin) {
        for (int offset = -kSmoothingRadius; offset <= kSmoothingRadius; ++offset) {
            result[bin] += double(counts[std::clamp(bin + offset, 0, kBins - 1)]);
        }
    }
    return result;
}

// The first bin from `from` on where the count of the bins from..bin reaches `fraction` of
// `total` (total > 0).
int percentileBin(const Counts& counts, int from, std::uint64_t total, double fraction) {
    std::uint64_t sum = 0;
    for (int bin = from; bin < kBins; ++bin) {
        sum += counts[bin];
        if (double(sum) >= fraction * double(total)) {
            return bin;
        }
    }
    return kBins - 1;
}

AutoTransferLandmarks findLandmarks(const Counts& counts) {
    AutoTransferLandmarks marks;
    const int threshold = otsuThreshold(counts);
    if (threshold < 0) {
        return marks;  // one value (or none): no background to tell from an object
    }
    const auto peak = std::max_element(counts.begin(), counts.begin() + threshold + 1);
    marks.backgroundPeak = int(peak - counts.begin());
    // From the peak up to the top of its smoothed hill, then down it while the smoothed count
    // does not rise: the first valley, never beyond the threshold.
    const std::array<double, kBins> smooth = smoothed(counts);
    int valley = marks.backgroundPeak;
    while (valley < threshold && smooth[valley + 1] > smooth[valley]) {
        ++valley;
    }
    while (valley < threshold && smooth[valley + 1] <= smooth[valley]) {
        ++valley;
    }
    marks.backgroundEnd = valley;
    std::uint64_t object = 0;
    for (int bin = marks.backgroundEnd + 1; bin < kBins; ++bin) {
        object += counts[bin];
    }
    marks.hasObject = object > 0;
    if (marks.hasObject) {
        const int from = marks.backgroundEnd + 1;
        marks.low = percentileBin(counts, from, object, kAutoLowPercentile);
        marks.median = percentileBin(counts, from, object, 0.5);
        marks.high = percentileBin(counts, from, object, kAutoHighPercentile);
    }
    return marks;
}

struct ControlPoint {
    float entry;
    glm::vec4 rgba;
};

// Linear between the points (sorted by entry), the end values outside them; where two points
// share an entry the later one holds from there on.
glm::vec4 sampleAt(const std::vector<ControlPoint>& points, float entry) {
    if (entry <= points.front().entry) {
        return points.front().rgba;
    }
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (entry < points[i].entry) {
            const ControlPoint& left = points[i - 1];
            const float t = (entry - left.entry) / (points[i].entry - left.entry);
            return left.rgba + (points[i].rgba - left.rgba) * t;
        }
    }
    return points.back().rgba;
}

}  // namespace

TransferFunction automaticTransferFunction(const Histogram& histogram,
                                           AutoTransferLandmarks* landmarks) {
    const AutoTransferLandmarks marks = findLandmarks(histogram.counts);
    if (landmarks != nullptr) {
        *landmarks = marks;
    }
    if (!marks.hasObject) {
        return TransferFunction();
    }
    const std::vector<ControlPoint> points = {
        {float(marks.backgroundEnd), {kValleyColor, 0.0f}},
        {float(marks.low), {glm::mix(kValleyColor, kMedianColor, 0.5f), kAutoLowOpacity}},
        {float(marks.median), {kMedianColor, kAutoMedianOpacity}},
        {float(marks.high), {kHighColor, kAutoHighOpacity}},
    };
    TransferFunction function;
    for (int i = 0; i < kBins; ++i) {
        glm::vec4 rgba = sampleAt(points, float(i));
        if (i >= marks.median && i < marks.high) {
            // Quadratic, not linear, from the median up: the upper half of the bulk (the soft
            // tissue of a foot up to 80 of 255) stays faint, and only the dense tail is opaque.
            const float t = float(i - marks.median) / float(marks.high - marks.median);
            rgba.a = kAutoMedianOpacity + (kAutoHighOpacity - kAutoMedianOpacity) * t * t;
        }
        function.setEntry(i, rgba);
    }
    return function;
}

TransferFunction automaticTransferFunction(const Volume& volume) {
    return automaticTransferFunction(computeHistogram(volume, defaultValueDomain(volume)));
}

}  // namespace voxscope::core
