#include "core/volume/histogram.h"

#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>

#include "core/volume/volume.h"
#include "core/volume/volume_scan.h"

namespace voxscope::core {

std::uint64_t Histogram::total() const {
    return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

std::uint64_t Histogram::largestCount() const {
    return *std::max_element(counts.begin(), counts.end());
}

namespace {

// Values that OutsideValues::Skip leaves out.
constexpr int kSkippedBin = -1;

int binOf(std::size_t value, ValueDomain domain, OutsideValues outside) {
    const float position = domain.entryPosition(float(value));
    const bool inside = position > -0.5f && position < kTransferEntryCount - 0.5f;
    return outside == OutsideValues::Skip && !inside ? kSkippedBin
                                                     : domain.nearestEntry(float(value));
}

}  // namespace

Histogram computeHistogram(const Volume& volume, ValueDomain domain, OutsideValues outside) {
    // From the counts per value of the volume's scan: 65536 values at most, whatever the voxel
    // count, so a zoomed view's histogram costs no pass over the voxels.
    const std::shared_ptr<const VolumeScan> scan = scanOf(volume);
    Histogram histogram;
    histogram.domain = domain;
    const std::optional<std::uint16_t> noData = volume.noData();
    for (std::size_t value = 0; value < scan->valueCounts.size(); ++value) {
        const std::uint64_t count = scan->valueCounts[value];
        const bool counted = count > 0 && !(noData && value == *noData);
        const int bin = counted ? binOf(value, domain, outside) : kSkippedBin;
        if (bin != kSkippedBin) {
            histogram.counts[std::size_t(bin)] += count;
        }
    }
    return histogram;
}

}  // namespace voxscope::core
