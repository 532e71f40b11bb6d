#pragma once

#include <filesystem>

#include "core/base/input_error.h"
#include "core/base/progress.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// Loads a volume in the assignment's raw layout (contracts section 3):
///   line 1 "X Y Z", line 2 "sx sy sz" (each ending in "\n" or "\r\n", spaces and tabs free),
///   then the voxels, x fastest. A payload of X*Y*Z bytes is 8-bit, 2*X*Y*Z bytes is 16-bit
///   unsigned little-endian.
/// The payload is read straight into the volume's own buffer (16 MiB chunks read in parallel),
/// and only after its size has been checked against the header, so a lying header never causes
/// a large allocation. Then the volume's one scan (Volume::updateValueRange).
/// Throws InputError naming the file, what was expected and what was found.
/// progress, when given, is called with the fraction read so far (0 to 1) between chunks; when
/// it returns false the load stops and throws LoadCancelled.
Volume loadRaw(const std::filesystem::path& path, const LoadProgress& progress = {});

}  // namespace voxscope::core
