#pragma once

#include <algorithm>
#include <cmath>

#include "core/base/shader_constants.h"

namespace voxscope::core {

class Volume;

/// The transfer function has this many entries (contracts section 2), as its 1D texture has.
inline constexpr int kTransferEntryCount = shader::kTransferEntryCount;

/// The raw value interval that the transfer function's 256 entries span: entry 0 sits at
/// `low`, entry 255 at `high`, evenly spaced (entry centres, as texel centres in the 1D texture).
/// For 8-bit data it is [0, 255], so entry i is value i; for 16-bit data it is the volume's own
/// [min, max] (contracts section 2), or a user window.
struct ValueDomain {
    float low = 0.0f;
    float high = 255.0f;

    /// Continuous entry coordinate of a raw value: 0 at low, 255 at high, unclamped.
    float entryPosition(float value) const {
        return (value - low) / (high - low) * (kTransferEntryCount - 1);
    }
    /// The entry whose centre is nearest to the value, clamped to [0, 255]. Histogram bins use
    /// this, so bin i counts exactly the voxels that a nearest lookup classifies with entry i.
    int nearestEntry(float value) const {
        const float rounded = std::floor(entryPosition(value) + 0.5f);
        return static_cast<int>(std::clamp(rounded, 0.0f, float(kTransferEntryCount - 1)));
    }
};

/// The default domain of a volume: [0, 255] for 8-bit raw files and phantoms, [min, max] for
/// 16-bit data and every medical file (widened to [min, min + 1] for a constant volume so that
/// the mapping stays defined).
ValueDomain defaultValueDomain(const Volume& volume);

}  // namespace voxscope::core
