#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "core/base/input_error.h"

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

// Closes and removes the temporary file of a write that failed, then throws.
[[noreturn]] void abandon(int fd, const std::filesystem::path& temporary,
                          const std::filesystem::path& path, int error) {
    if (fd >= 0) {
        ::close(fd);
    }
    ::unlink(temporary.c_str());
    failWrite(path, std::strerror(error));
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
    const std::filesystem::path temporary = temporarySibling(path);
    // An existing file keeps its permissions; a new one gets 0666 less the umask, like any file.
    struct stat old {};
    const bool replacing = ::stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        failWrite(path, std::strerror(errno));
    }
    for (std::size_t written = 0; written < contents.size();) {
        const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            abandon(fd, temporary, path, n < 0 ? errno : EIO);
        }
        written += std::size_t(n);
    }
    if (replacing && ::fchmod(fd, old.st_mode & 07777) != 0) {
        abandon(fd, temporary, path, errno);
    }
    // On disk before the rename: after a crash the name holds the old file or the whole new one,
    // never a new name over missing data.
    // EINVAL: a file system that cannot sync; the write itself went well.
    if (::fsync(fd) != 0 && errno != EINVAL) {
        abandon(fd, temporary, path, errno);
    }
    if (::close(fd) != 0) {
        abandon(-1, temporary, path, errno);
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        abandon(-1, temporary, path, errno);
    }
    // The rename itself lives in the folder: a best effort to make it durable too.
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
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
