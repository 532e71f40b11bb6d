#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "core/input_error.h"

namespace voxscope::core {

namespace {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
    std::random_device entropy;
    auto name = path.filename().string() + ".tmp-" + std::to_string(entropy());
    return path.parent_path() / name;
}

[[noreturn]] void failWrite(const std::filesystem::path& path, const std::string& reason) {
    throw InputError(path.string() + ": expected a writable file, found an error: " + reason);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
    const std::filesystem::path temporary = temporarySibling(path);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            failWrite(path, std::strerror(errno));
        }
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out) {
            const std::string reason = std::strerror(errno);
            out.close();
            std::remove(temporary.c_str());
            failWrite(path, reason);
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary);
        failWrite(path, ec.message());
    }
}

std::string readWholeFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path.string() + ": expected a file, found a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw InputError(path.string() +
                         ": expected a readable file, found an error: " + std::strerror(errno));
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size > maxBytes) {
        throw InputError(path.string() + ": expected a file of at most " +
                         std::to_string(maxBytes) + " bytes, found " +
                         (ec ? ec.message() : std::to_string(size) + " bytes"));
    }
    std::string contents(size, '\0');
    in.read(contents.data(), static_cast<std::streamsize>(size));
    contents.resize(static_cast<std::size_t>(in.gcount()));
    return contents;
}

}  // namespace voxscope::core
