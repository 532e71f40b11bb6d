#include "core/io/isolated_reader.h"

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

// Runs voxscope-read with these arguments until it answers with a message of kind `answer`
// (the volume or the series list) and hands that to take, which returns the result.
template <class Result, class Take>
Result runReader(const std::filesystem::path& path, const std::vector<std::string>& arguments,
                 std::string_view answer, const LoadProgress& progress, Take&& take) {
    const std::string program = medicalReaderProgram().string();
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::optional<ChildProcess> started;
    try {
        started.emplace(program, argv);
    } catch (const std::system_error& error) {
        throw InputError(path.string() + ": cannot start the medical reader " + program + ": " +
                         error.code().message());
    }
    ChildProcess& child = *started;
    double fraction = 0.0;
    ReaderChannel channel(child, [&] { return !progress || progress(fraction); });
    std::optional<std::string> refusal;
    std::optional<Result> result;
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
            result = take(*message, channel);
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
    return runReader<MedicalVolume>(
        path, arguments, protocol::kVolume, options.progress,
        [&](const ReaderMessage& header, ReaderChannel& channel) -> std::optional<MedicalVolume> {
            MedicalVolume read =
                decodingFor(path, [&] { return protocol::decodeVolumeHeader(header.bytes()); });
            if (!channel.readExactly(read.volume.bytes())) {
                return std::nullopt;  // cut short: the child died while sending
            }
            read.volume.updateValueRange();
            return read;
        });
}

std::vector<SeriesSummary> findDicomSeriesIsolated(const std::filesystem::path& path) {
    return runReader<std::vector<SeriesSummary>>(
        path, {"series", path.string()}, protocol::kSeries, {},
        [&](const ReaderMessage& answer, ReaderChannel&) {
            return decodingFor(path, [&] { return protocol::decodeSeries(answer.bytes()); });
        });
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
