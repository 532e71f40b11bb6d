// voxscope-read: reads one medical file or DICOM folder and sends it to the parent that started
// it (core/io/isolated_reader.cpp), in the messages of core/io/reader_protocol.h on stdout, the
// voxels into the file open as fd 3. A library that aborts or crashes here takes only this
// process down.
//
//     voxscope-read volume PATH [SERIES_UID] 3>VOXELS
//     voxscope-read series PATH
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "core/base/input_error.h"
#include "core/io/medical/medical_reader.h"
#include "core/io/reader_protocol.h"

namespace {

namespace protocol = voxscope::core::reader_protocol;

// The messages' own descriptor; fd 1 itself goes to stderr, so that whatever a library prints
// on stdout cannot break a message.
int g_channel = -1;

constexpr int kVoxelFd = 3;

void writeAll(int fd, std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t wrote = ::write(fd, bytes.data(), bytes.size());
        if (wrote <= 0) {
            std::_Exit(3);  // the parent has gone (or cancelled), or fd 3 is not open
        }
        bytes = bytes.subspan(std::size_t(wrote));
    }
}

template <class Bytes>
void send(std::string_view kind, const Bytes& payload) {
    const std::string line = protocol::messageLine(kind, payload.size());
    writeAll(g_channel, std::as_bytes(std::span(line.data(), line.size())));
    writeAll(g_channel, std::as_bytes(std::span(payload.data(), payload.size())));
}

bool sendProgress(double fraction) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, fraction).ptr;
    send(protocol::kProgress, std::string_view(text, std::size_t(end - text)));
    return true;  // a cancel kills this process instead
}

void sendVolume(const std::string& path, const std::string& seriesUid) {
    voxscope::core::MedicalReadOptions options;
    options.seriesUid = seriesUid;
    options.progress = sendProgress;
    const voxscope::core::MedicalVolume read = voxscope::core::readMedicalVolume(path, options);
    writeAll(kVoxelFd, read.volume.bytes());
    send(protocol::kVolume, protocol::encodeVolumeHeader(read));
}

}  // namespace

int main(int argc, char** argv) {
    const std::string_view mode = argc > 1 ? argv[1] : "";
    if (!((mode == "volume" && (argc == 3 || argc == 4)) || (mode == "series" && argc == 3))) {
        std::fprintf(stderr,
                     "usage: voxscope-read volume PATH [SERIES_UID] 3>VOXELS | series PATH\n");
        return 2;
    }
    g_channel = ::dup(1);
    ::dup2(2, 1);
    const std::string path = argv[2];
    try {
        if (mode == "series") {
            send(protocol::kSeries, protocol::encodeSeries(voxscope::core::findDicomSeries(path)));
        } else {
            sendVolume(path, argc == 4 ? argv[3] : "");
        }
        return 0;
    } catch (const voxscope::core::InputError& error) {
        send(protocol::kRefused, std::string_view(error.what()));
    } catch (const std::exception& error) {
        send(protocol::kRefused, path + ": the reader failed: " + error.what());
    }
    return 1;
}
