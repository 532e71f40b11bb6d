#pragma once

#include <array>
#include <cstdint>

#include "core/volume/value_domain.h"

namespace voxscope::core {

class Volume;

/// Voxel counts in the 256 bins of the transfer function's domain: bin i holds the voxels whose
/// nearest transfer-function entry is i (ValueDomain::nearestEntry), so the histogram drawn
/// behind the editor lines up with the curves exactly.
struct Histogram {
    std::array<std::uint64_t, kTransferEntryCount> counts{};
    ValueDomain domain;

    std::uint64_t total() const;
    std::uint64_t largestCount() const;
};

/// What becomes of values outside the domain (beyond half an entry past either end).
enum class OutsideValues {
    ClampToEnds,  // counted in the end bins, as the transfer function classifies them
    Skip,         // not counted: a zoomed view's histogram of the values in view
};

/// From the volume's value counts (Volume::scan): no pass over the voxels.
Histogram computeHistogram(const Volume& volume, ValueDomain domain,
                           OutsideValues outside = OutsideValues::ClampToEnds);

}  // namespace voxscope::core
