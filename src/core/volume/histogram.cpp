#include "core/volume/histogram.h"

#include <algorithm>
#include <numeric>
#include <optional>
#include <span>
#include <vector>

#include "core/volume/volume.h"

namespace voxscope::core {

std::uint64_t Histogram::total() const {
    return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

std::uint64_t Histogram::largestCount() const {
    return *std::max_element(counts.begin(), counts.end());
}

namespace {

// Counts through a table from every representable value to its bin, so the per-voxel work is
// one load and one increment. Four interleaved count arrays keep runs of equal values (air in CT)
// from serialising on one counter.
// Values that OutsideValues::Skip leaves out, and the volume's no-data value, go to this extra
// bin, which is then dropped.
constexpr int kSkippedBin = kTransferEntryCount;

template <class Voxel>
std::array<std::uint64_t, kTransferEntryCount> countBins(std::span<const Voxel> voxels,
                                                         ValueDomain domain, OutsideValues outside,
                                                         std::optional<std::uint16_t> noData) {
    constexpr std::size_t kValueCount = std::size_t{1} << (8 * sizeof(Voxel));
    std::vector<std::uint16_t> binOfValue(kValueCount);
    for (std::size_t value = 0; value < kValueCount; ++value) {
        const float position = domain.entryPosition(float(value));
        const bool inside = position > -0.5f && position < kTransferEntryCount - 0.5f;
        binOfValue[value] = outside == OutsideValues::Skip && !inside
                                ? std::uint16_t(kSkippedBin)
                                : std::uint16_t(domain.nearestEntry(float(value)));
    }
    if (noData && *noData < kValueCount) {
        binOfValue[*noData] = std::uint16_t(kSkippedBin);
    }
    std::array<std::array<std::uint64_t, kTransferEntryCount + 1>, 4> partial{};
    const std::size_t whole = voxels.size() / 4 * 4;
    for (std::size_t i = 0; i < whole; i += 4) {
        ++partial[0][binOfValue[voxels[i]]];
        ++partial[1][binOfValue[voxels[i + 1]]];
        ++partial[2][binOfValue[voxels[i + 2]]];
        ++partial[3][binOfValue[voxels[i + 3]]];
    }
    for (std::size_t i = whole; i < voxels.size(); ++i) {
        ++partial[0][binOfValue[voxels[i]]];
    }
    std::array<std::uint64_t, kTransferEntryCount> counts{};
    for (int bin = 0; bin < kTransferEntryCount; ++bin) {
        counts[bin] = partial[0][bin] + partial[1][bin] + partial[2][bin] + partial[3][bin];
    }
    return counts;
}

}  // namespace

Histogram computeHistogram(const Volume& volume, ValueDomain domain, OutsideValues outside) {
    Histogram histogram;
    histogram.domain = domain;
    histogram.counts = volume.visitVoxels(
        [&](auto voxels) { return countBins(voxels, domain, outside, volume.noData()); });
    return histogram;
}

}  // namespace voxscope::core
