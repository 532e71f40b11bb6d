#pragma once

#include <string>
#include <string_view>

#include "core/volume/volume.h"

namespace voxscope::core {

/// Opens what a user names on the command line or in a scene file:
///   "phantom:shepp-logan[:N]", "phantom:shepp-logan-modified[:N]", "phantom:marschner-lobb[:N]"
///   (N voxels per side, 2..512; defaults 128 and 41), or else the path of a raw volume file.
/// Throws InputError for an unknown phantom, a bad size, or a file loadRaw refuses.
Volume openVolume(std::string_view source);

/// "phantom" for the built-in phantoms, "raw" for files.
std::string volumeSourceFormat(std::string_view source);

}  // namespace voxscope::core
