#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "core/base/shader_constants.h"
#include "core/volume/patient_space.h"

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
    bool operator==(const ValueDomain&) const = default;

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

/// A value interval in data units (contracts section 5: after the file's rescale, Hounsfield
/// units for CT): the range a transfer function covers, as a person reads and types it.
struct DataRange {
    double low = 0.0;
    double high = 255.0;
    bool operator==(const DataRange&) const = default;
};

/// The data-unit interval that a domain of raw stored values spans.
DataRange dataRangeOf(ValueDomain domain, const DataUnits& units);
/// The domain of raw stored values whose entries span a data-unit interval: the renderers read
/// raw values, so a range typed in data units reaches them this way.
ValueDomain domainForDataRange(DataRange range, const DataUnits& units);

/// --tf-range (contracts section 5): the range a transfer function covers, in data units.
struct TransferRangeChoice {
    bool fromFile = false;           // `file`: the --tf file's own x values, as data units
    std::optional<DataRange> range;  // `LO,HI`; neither: the volume's default range
};
/// Parses --tf-range's text (empty: the default); throws InputError naming --tf-range for
/// anything but `file` or two finite numbers LO,HI with LO < HI.
TransferRangeChoice parseTransferRange(std::string_view text);

/// The default domain of a volume: [0, 255] for 8-bit raw files and phantoms, [min, max] for
/// 16-bit data and every medical file (widened to [min, min + 1] for a constant volume so that
/// the mapping stays defined).
ValueDomain defaultValueDomain(const Volume& volume);

}  // namespace voxscope::core
