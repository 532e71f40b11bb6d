#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

/// A transfer function with the name its preset file gives it.
struct NamedTransferFunction {
    std::string name;
    TransferFunction function;
    /// From the smallest to the largest x of the file's two lists: the data-unit range that the
    /// entries cover when the file is read with PresetX::DataUnits.
    DataRange fileRange;
};

/// How a ParaView preset's x values are read (contracts section 5, --tf-range).
enum class PresetX {
    Stretched,  // each list's own x range onto entries 0..255, whatever the units (ParaView's
                // habit)
    DataUnits,  // x in data units: the entries cover fileRange, each list sampled at its values
};

/// Reads a ParaView colour-map preset (contracts section 2): a JSON array of presets, of which
/// the one named presetName is used, or the first when presetName is empty. Each of "RGBPoints"
/// (x, r, g, b) and "Points" (x, alpha, midpoint, sharpness) has its own x range mapped onto the
/// entries 0..255, and each entry is linearly interpolated at its x; without "Points" alpha is
/// the default ramp; with PresetX::DataUnits both lists are sampled at the same data values
/// over fileRange (the end values outside a list). Midpoint and sharpness are read but not applied
/// (linear interpolation), and colours are interpolated in RGB whatever "ColorSpace" says: both are
/// exact at the points. Throws InputError naming the source and the problem.
NamedTransferFunction parseTransferFunction(std::string_view json, std::string_view sourceName,
                                            std::string_view presetName = {},
                                            PresetX x = PresetX::Stretched);
NamedTransferFunction readTransferFunction(const std::filesystem::path& path,
                                           std::string_view presetName = {},
                                           PresetX x = PresetX::Stretched);

/// The preset text of all 256 entries, entry i at x = low + (high - low) * i / 255 in data units
/// over `range` (0..255 by default), one point per line, every number with the digits that read
/// back to the same value, so that reading it with PresetX::DataUnits gives the same entries over
/// the same range.
std::string formatTransferFunction(const TransferFunction& function, std::string_view name,
                                   DataRange range = {});
/// Writes formatTransferFunction atomically (writeFileAtomically).
void writeTransferFunction(const std::filesystem::path& path, const TransferFunction& function,
                           std::string_view name, DataRange range = {});

}  // namespace voxscope::core
