#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace voxscope::core {

/// Writes the whole file or nothing: the contents go to a temporary file in the same folder,
/// flushed to disk (fsync), which then replaces the target with one rename; a replaced file's
/// permissions carry over. A failure (read-only folder, full disk, a folder in the way) throws
/// InputError naming the file and the reason, removes the temporary file and leaves any old
/// file untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file, refusing one larger than maxBytes. Throws InputError naming the file.
std::string readWholeFile(const std::filesystem::path& path, std::uintmax_t maxBytes);

}  // namespace voxscope::core
