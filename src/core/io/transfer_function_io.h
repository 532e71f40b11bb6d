#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/transfer/transfer_function.h"

namespace voxscope::core {

/// A transfer function with the name its preset file gives it.
struct NamedTransferFunction {
    std::string name;
    TransferFunction function;
};

/// Reads a ParaView colour-map preset (contracts section 2): a JSON array of presets, of which
/// the one named presetName is used, or the first when presetName is empty. Each of "RGBPoints"
/// (x, r, g, b) and "Points" (x, alpha, midpoint, sharpness) has its own x range mapped onto the
/// entries 0..255, and each entry is linearly interpolated at its x; without "Points" alpha is
/// the default ramp. Midpoint and sharpness are read but not applied (linear interpolation), and
/// colours are interpolated in RGB whatever "ColorSpace" says: both are exact at the points.
/// Throws InputError naming the source and the problem.
NamedTransferFunction parseTransferFunction(std::string_view json, std::string_view sourceName,
                                            std::string_view presetName = {});
NamedTransferFunction readTransferFunction(const std::filesystem::path& path,
                                           std::string_view presetName = {});

/// The preset text of all 256 entries at x = 0..255, one point per line, every number with the
/// digits that read back to the same float.
std::string formatTransferFunction(const TransferFunction& function, std::string_view name);
/// Writes formatTransferFunction atomically (writeFileAtomically).
void writeTransferFunction(const std::filesystem::path& path, const TransferFunction& function,
                           std::string_view name);

}  // namespace voxscope::core
