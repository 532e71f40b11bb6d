#pragma once

#include <array>
#include <cstdint>

#include "core/transfer/value_domain.h"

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

/// One pass over the voxels. Values outside the domain count in the end bins.
Histogram computeHistogram(const Volume& volume, ValueDomain domain);

}  // namespace voxscope::core
