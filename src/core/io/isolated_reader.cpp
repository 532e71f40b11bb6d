#include "core/io/isolated_reader.h"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "core/base/progress.h"
#include "core/io/child_process.h"
#include "core/io/medical/medical_reader.h"
#include "core/io/reader_channel.h"
#include "core/io/reader_protocol.h"

namespace voxscope::core {

namespace {

namespace protocol = reader_protocol;

std::string libraryOf(const std::filesystem::path& path) {
    const std::string format = medicalFormatOf(path);
    if (format == "nifti") {
        return "the NIfTI library (libnifti2)";
    }
    if (format == "nrrd" || format == "metaimage") {
        return "ITK";
    }
    return "the DICOM library (GDCM)";
}

std::string signalName(int signal) {
    const char* name = sigabbrev_np(signal);
    return name ? std::string("SIG") + name : "signal " + std::to_string(signal);
}

// What the child said last on stderr, for the refusal: from "Assertion" on where an assert()
// failed (the function signature before it is long and says little), else the line itself.
std::string lastWords(std::string line) {
    if (const std::size_t assertion = line.find("Assertion"); assertion != std::string::npos) {
        line.erase(0, assertion);
    }
    constexpr std::size_t kMostBytes = 200;
    if (line.size() > kMostBytes) {
        line = line.substr(0, kMostBytes) + "...";
    }
    for (char& c : line) {
        c = (c >= ' ' && c <= '~') ? c : '?';
    }
    return line;
}

[[noreturn]] void throwStopped(const std::filesystem::path& path, const ChildExit& exit,
                               const std::string& stderrLine) {
    const std::string library = libraryOf(path);
    std::string found;
    if (exit.signal == 0) {
        found = "one whose reader stopped with exit status " + std::to_string(exit.status);
    } else {
        const char* what = exit.signal == SIGABRT ? "abort" : "crash";
        found = "one that made it " + std::string(what) + " (" + signalName(exit.signal) + ")";
    }
    if (!stderrLine.empty()) {
        found += ": " + lastWords(stderrLine);
    }
    try {
        InputErrorSource(path.string()).fail("", "a file " + library + " can read", found);
    } catch (const InputError& error) {
        throw ReaderStopped(error.what(), exit);
    }
}

double fractionOf(const std::string& text) {
    double fraction = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), fraction);
    return fraction;
}

// The voxels of the answer: a memory file (memfd) that the child gets as fd 3 and fills before
// it sends the header, read here once the child has exited. One copy into the Volume, as
// through a pipe, but without a wake-up of each process per pipeful: on a loaded machine those
// cost more than the copy.
class VoxelFile {
public:
    VoxelFile() : m_fd(memfd_create("voxscope-voxels", MFD_CLOEXEC)) {
        if (m_fd < 0) {
            throw std::system_error(errno, std::generic_category(), "memfd_create");
        }
    }
    ~VoxelFile() { ::close(m_fd); }
    VoxelFile(const VoxelFile&) = delete;
    VoxelFile& operator=(const VoxelFile&) = delete;

    int fd() const { return m_fd; }

    /// False unless the file holds exactly target.size() bytes, now in target.
    bool readInto(std::span<std::byte> target) const {
        struct stat status {};
        if (fstat(m_fd, &status) != 0 || std::uint64_t(status.st_size) != target.size()) {
            return false;
        }
        for (std::size_t done = 0; done < target.size();) {
            const ssize_t got =
                ::pread(m_fd, target.data() + done, target.size() - done, off_t(done));
            if (got <= 0 && !(got < 0 && errno == EINTR)) {
                return false;
            }
            done += std::size_t(std::max<ssize_t>(got, 0));
        }
        return true;
    }

private:
    int m_fd;
};

ChildProcess startReader(const std::filesystem::path& path, std::vector<std::string> arguments,
                         int voxelFd) {
    const std::string program = medicalReaderProgram().string();
    arguments.insert(arguments.begin(), program);
    try {
        return ChildProcess(program, arguments, voxelFd);
    } catch (const std::system_error& error) {
        throw InputError(path.string() + ": cannot start the medical reader " + program + ": " +
                         error.code().message());
    }
}

// Runs voxscope-read with these arguments (voxelFd, if not -1, becomes its fd 3) and returns
// its answer, a message of kind `answer`, once it has exited cleanly; else throws its refusal
// or how it stopped.
ReaderMessage runReader(const std::filesystem::path& path,
                        const std::vector<std::string>& arguments, std::string_view answer,
                        const LoadProgress& progress, int voxelFd = -1) {
    ChildProcess child = startReader(path, arguments, voxelFd);
    double fraction = 0.0;
    ReaderChannel channel(child, [&] { return !progress || progress(fraction); });
    std::optional<std::string> refusal;
    std::optional<ReaderMessage> result;
    while (auto message = channel.next()) {
        if (message->kind == protocol::kProgress) {
            fraction = fractionOf(message->payload);
            if (progress && !progress(fraction)) {
                throw LoadCancelled();
            }
        } else if (message->kind == protocol::kRefused) {
            refusal = message->payload;
            break;
        } else if (message->kind == answer) {
            result = std::move(message);
            break;
        } else {
            throw InputError(path.string() + ": the reader sent a message of unknown kind '" +
                             lastWords(message->kind) + "'");
        }
    }
    if (!result && !refusal && channel.stdoutOpen()) {
        child.kill();
        throw InputError(path.string() + ": the reader's answer did not make sense");
    }
    channel.drainStderr();
    const ChildExit exit = child.wait();
    if (result && exit.signal == 0 && exit.status == 0) {
        return std::move(*result);
    }
    if (refusal && exit.signal == 0) {
        throw InputError(*refusal);
    }
    throwStopped(path, exit, channel.lastStderrLine());
}

template <class F>
auto decodingFor(const std::filesystem::path& path, F&& decode) {
    try {
        return decode();
    } catch (const std::invalid_argument& error) {
        throw InputError(path.string() + ": " + error.what());
    }
}

}  // namespace

MedicalVolume readMedicalVolumeIsolated(const std::filesystem::path& path,
                                        const MedicalReadOptions& options) {
    std::vector<std::string> arguments{"volume", path.string()};
    if (!options.seriesUid.empty()) {
        arguments.push_back(options.seriesUid);
    }
    const VoxelFile voxels;
    const ReaderMessage header =
        runReader(path, arguments, protocol::kVolume, options.progress, voxels.fd());
    MedicalVolume read =
        decodingFor(path, [&] { return protocol::decodeVolumeHeader(header.bytes()); });
    if (!voxels.readInto(read.volume.bytes())) {
        throw InputError(path.string() + ": the reader's voxels are not the " +
                         std::to_string(read.volume.byteCount()) + " bytes its header says");
    }
    read.volume.updateValueRange();
    return read;
}

std::vector<SeriesSummary> findDicomSeriesIsolated(const std::filesystem::path& path) {
    const ReaderMessage answer = runReader(path, {"series", path.string()}, protocol::kSeries, {});
    return decodingFor(path, [&] { return protocol::decodeSeries(answer.bytes()); });
}

std::filesystem::path medicalReaderProgram() {
    std::error_code error;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        const auto beside = self.parent_path() / "voxscope-read";
        if (std::filesystem::exists(beside, error)) {
            return beside;
        }
    }
    return VOXSCOPE_READER_BUILD_PATH;
}

}  // namespace voxscope::core
