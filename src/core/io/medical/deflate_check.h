#pragma once

#include <cstdint>
#include <filesystem>

#include "core/base/input_error.h"

namespace voxscope::core::medical {

/// Inflates the zlib or gzip stream at offset in file (to nowhere, in chunks) and refuses one
/// that is corrupt or holds fewer than expectedBytes: MetaIO reads such a stream without
/// complaint and leaves the rest of the voxels unwritten, ITK's NrrdIO leaks on one.
void checkDeflateStream(const std::filesystem::path& file, std::uint64_t offset,
                        std::uint64_t expectedBytes, const InputErrorSource& err);

}  // namespace voxscope::core::medical
