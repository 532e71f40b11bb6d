#include "core/io/medical/regular_file.h"

#include <fstream>

namespace voxscope::core::medical {

std::uint64_t regularFileBytes(const std::filesystem::path& path, const InputErrorSource& err) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        err.fail("", "an existing file", "no such file");
    }
    if (!std::filesystem::is_regular_file(status)) {
        err.fail("", "a regular file", "a directory, device, pipe or socket");
    }
    const std::uint64_t bytes = std::filesystem::file_size(path, ec);
    if (ec || !std::ifstream(path, std::ios::binary)) {
        err.fail("", "a readable file", "one that cannot be opened");
    }
    return bytes;
}

}  // namespace voxscope::core::medical
