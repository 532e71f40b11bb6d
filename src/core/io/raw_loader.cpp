#include "core/io/raw_loader.h"

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include "core/base/input_error.h"

namespace voxscope::core {

namespace {

// Both header lines must lie within this many bytes from the start of the file; a file without
// two newlines there is not in the raw layout (and we never scan a binary file for one).
constexpr std::size_t kMaxHeaderBytes = 4096;

struct Header {
    glm::ivec3 dims;
    glm::vec3 spacing;
    std::uint64_t byteCount;  // bytes before the payload, both newlines included
};

// The header text quoted in a message (core::quoteFound).
std::string quoted(std::string_view text) { return quoteFound(text); }

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t pos = 0;
    while (pos < line.size()) {
        const std::size_t start = line.find_first_not_of(" \t\r", pos);
        if (start == std::string_view::npos) {
            break;
        }
        const std::size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
        fields.push_back(line.substr(start, end - start));
        pos = end;
    }
    return fields;
}

std::uint64_t parseDimension(std::string_view field, std::string_view line,
                             const InputErrorSource& err) {
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    const bool whole = ec == std::errc() && end == field.data() + field.size();
    if (!whole && ec == std::errc::result_out_of_range) {
        err.fail("line 1", "dimensions that fit in 64 bits", quoted(line));
    }
    if (!whole || value == 0) {
        err.fail("line 1", "three positive integers 'X Y Z'",
                 quoted(line) + " (" + quoted(field) + " is not a positive integer)");
    }
    return value;
}

float parseSpacing(std::string_view field, std::string_view line, const InputErrorSource& err) {
    float value = 0.0f;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    const bool whole = ec == std::errc() && end == field.data() + field.size();
    if (!whole || !std::isfinite(value) || value <= 0.0f) {
        err.fail("line 2", "three positive numbers 'sx sy sz'",
                 quoted(line) + " (" + quoted(field) + " is not a positive number)");
    }
    return value;
}

glm::ivec3 parseDimensions(std::string_view line, const InputErrorSource& err) {
    const auto fields = splitFields(line);
    if (fields.size() != 3) {
        err.fail("line 1", "three positive integers 'X Y Z'", quoted(line));
    }
    std::uint64_t dims[3];
    for (int axis = 0; axis < 3; ++axis) {
        dims[axis] = parseDimension(fields[axis], line, err);
    }
    // Twice the voxel count (the 16-bit payload) must fit, so later size sums cannot wrap.
    std::uint64_t bytes16 = 0;
    if (__builtin_mul_overflow(dims[0], dims[1], &bytes16) ||
        __builtin_mul_overflow(bytes16, dims[2], &bytes16) ||
        __builtin_mul_overflow(bytes16, std::uint64_t{2}, &bytes16)) {
        err.fail("line 1", "a voxel count X*Y*Z whose 16-bit size fits in 64 bits",
                 quoted(line) + ", which overflows");
    }
    constexpr std::uint64_t kMaxDimension = std::numeric_limits<int>::max();
    for (const std::uint64_t dim : dims) {
        if (dim > kMaxDimension) {
            err.fail("line 1", "each dimension at most " + std::to_string(kMaxDimension),
                     quoted(line));
        }
    }
    return {int(dims[0]), int(dims[1]), int(dims[2])};
}

glm::vec3 parseSpacings(std::string_view line, const InputErrorSource& err) {
    const auto fields = splitFields(line);
    if (fields.size() != 3) {
        err.fail("line 2", "three positive numbers 'sx sy sz'", quoted(line));
    }
    return {parseSpacing(fields[0], line, err), parseSpacing(fields[1], line, err),
            parseSpacing(fields[2], line, err)};
}

Header parseHeader(std::string_view head, const InputErrorSource& err) {
    const std::size_t end1 = head.find('\n');
    if (end1 == std::string_view::npos) {
        err.fail("line 1", "'X Y Z' ending in a newline",
                 head.empty() ? std::string("an empty file") : quoted(head));
    }
    const std::size_t end2 = head.find('\n', end1 + 1);
    if (end2 == std::string_view::npos) {
        err.fail("line 2", "'sx sy sz' ending in a newline",
                 end1 + 1 == head.size() ? std::string("the end of the file")
                                         : quoted(head.substr(end1 + 1)));
    }
    Header header;
    header.dims = parseDimensions(head.substr(0, end1), err);
    header.spacing = parseSpacings(head.substr(end1 + 1, end2 - end1 - 1), err);
    header.byteCount = end2 + 1;
    return header;
}

VoxelType voxelTypeForPayload(const Header& header, std::uint64_t payloadBytes,
                              const InputErrorSource& err) {
    const glm::ivec3 d = header.dims;
    const std::uint64_t voxels = std::uint64_t(d.x) * std::uint64_t(d.y) * std::uint64_t(d.z);
    if (payloadBytes == voxels) {
        return VoxelType::UInt8;
    }
    if (payloadBytes == 2 * voxels) {
        return VoxelType::UInt16;
    }
    const std::string grid =
        std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
    err.fail("payload",
             std::to_string(voxels) + " bytes (8-bit) or " + std::to_string(2 * voxels) +
                 " bytes (16-bit) for " + grid + " voxels",
             std::to_string(payloadBytes) + " bytes");
}

void swapBytesOnBigEndianHosts(Volume& volume) {
    if constexpr (std::endian::native == std::endian::big) {
        if (volume.type() == VoxelType::UInt16) {
            for (auto& value : volume.voxels16()) {
                value = static_cast<std::uint16_t>((value << 8) | (value >> 8));
            }
        }
    }
}

// Chunks the payload is read in: each a pread of its own, so that the page faults and the
// kernel's zeroing of the fresh buffer, most of a large load's time, are shared out over the
// cores (TBB) instead of falling on one.
constexpr std::size_t kChunkBytes = std::size_t{16} << 20;

// Reads `count` bytes at `offset` of the file into `destination`, however many calls it takes.
void readChunk(int file, std::uint64_t offset, std::byte* destination, std::size_t count,
               std::uint64_t payloadStart, std::size_t payloadBytes, const InputErrorSource& err) {
    std::size_t done = 0;
    while (done < count) {
        const ssize_t got = pread(file, destination + done, count - done, off_t(offset + done));
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            err.fail("payload", std::to_string(payloadBytes) + " readable bytes",
                     std::to_string(offset + done - payloadStart) +
                         " (the file changed or could not be read)");
        }
        done += std::size_t(got);
    }
}

// The payload at `offset` into the volume's buffer, chunks in parallel. With a progress
// callback, in rounds of a few chunks a core, the callback called on this thread between rounds
// so that the progress bar and the cancel button stay responsive.
void readPayload(int file, std::uint64_t offset, std::span<std::byte> destination,
                 const LoadProgress& progress, const InputErrorSource& err) {
    const std::size_t chunks = (destination.size() + kChunkBytes - 1) / kChunkBytes;
    const std::size_t perRound =
        progress ? std::size_t(4 * tbb::this_task_arena::max_concurrency()) : chunks;
    for (std::size_t first = 0; first < chunks; first += perRound) {
        const std::size_t last = std::min(chunks, first + perRound);
        tbb::parallel_for(first, last, [&](std::size_t chunk) {
            const std::size_t start = chunk * kChunkBytes;
            const std::size_t count = std::min(kChunkBytes, destination.size() - start);
            readChunk(file, offset + start, destination.data() + start, count, offset,
                      destination.size(), err);
        });
        if (progress && !progress(double(last) / double(chunks))) {
            throw LoadCancelled();
        }
    }
}

// Closes the file descriptor it holds.
struct OpenFile {
    int descriptor;
    ~OpenFile() {
        if (descriptor >= 0) {
            close(descriptor);
        }
    }
};

}  // namespace

Volume loadRaw(const std::filesystem::path& path, const LoadProgress& progress) {
    const InputErrorSource err(path.string());
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        err.fail("", "an existing raw volume file", "no such file");
    }
    if (std::filesystem::is_directory(status)) {
        err.fail("", "a raw volume file", "a directory");
    }
    if (!std::filesystem::is_regular_file(status)) {
        err.fail("", "a regular raw volume file", "a device, pipe or socket");
    }
    std::ifstream in(path, std::ios::binary);
    const std::uint64_t fileBytes = std::filesystem::file_size(path, ec);
    if (!in || ec) {
        err.fail("", "a readable file", std::string("an error: ") + std::strerror(errno));
    }

    std::string head(std::min<std::uint64_t>(fileBytes, kMaxHeaderBytes), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const Header header = parseHeader(head, err);
    const std::uint64_t payloadBytes = fileBytes - header.byteCount;
    const VoxelType type = voxelTypeForPayload(header, payloadBytes, err);

    Volume volume(header.dims, header.spacing, type);
    const OpenFile file{open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (file.descriptor < 0) {
        err.fail("", "a readable file", std::string("an error: ") + std::strerror(errno));
    }
    readPayload(file.descriptor, header.byteCount, volume.bytes(), progress, err);
    swapBytesOnBigEndianHosts(volume);
    volume.updateValueRange();
    return volume;
}

}  // namespace voxscope::core
