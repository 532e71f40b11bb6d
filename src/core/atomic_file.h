#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace voxscope::core {

/// Writes the whole file or nothing: the contents go to a temporary file in the same folder,
/// which then replaces the target with one rename. A failure (read-only folder, full disk)
/// throws InputError naming the file and the reason, and leaves any old file untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file, refusing one larger than maxBytes. Throws InputError naming the file.
std::string readWholeFile(const std::filesystem::path& path, std::uintmax_t maxBytes);

}  // namespace voxscope::core
