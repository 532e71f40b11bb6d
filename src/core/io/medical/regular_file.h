#pragma once

#include <cstdint>
#include <filesystem>

#include "core/base/input_error.h"

namespace voxscope::core::medical {

/// The file's size, after checking that it is a readable regular file.
std::uint64_t regularFileBytes(const std::filesystem::path& path, const InputErrorSource& err);

}  // namespace voxscope::core::medical
