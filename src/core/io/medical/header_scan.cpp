#include "core/io/medical/header_scan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <string>
#include <string_view>

#include "core/io/medical/format_readers.h"
#include "core/io/medical/regular_file.h"

namespace voxscope::core::medical {

namespace {

// Headers are text of a few kilobytes; the search for their end stops here in a binary file.
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

std::string lowerCase(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return lower;
}

std::string_view trimmed(std::string_view text) {
    const std::size_t start = text.find_first_not_of(" \t\r");
    if (start == std::string_view::npos) {
        return {};
    }
    return text.substr(start, text.find_last_not_of(" \t\r") - start + 1);
}

std::string readHead(const std::filesystem::path& path, std::uint64_t fileBytes) {
    std::string head(std::min<std::uint64_t>(fileBytes, kMaxHeaderBytes), '\0');
    std::ifstream(path, std::ios::binary).read(head.data(), std::streamsize(head.size()));
    return head;
}

// A detached data file, named relative to the header's folder; a list or a pattern of files
// (NRRD's "LIST", "%d" patterns; MetaImage's LIST) is not read.
std::uint64_t detachedBytes(const std::filesystem::path& header, std::string_view name,
                            const InputErrorSource& err) {
    if (name.find(' ') != std::string_view::npos || name.find('%') != std::string_view::npos ||
        lowerCase(name) == "list") {
        err.fail("data file", "one file holding the voxels", quoteFound(name));
    }
    const std::filesystem::path data = header.parent_path() / std::string(name);
    return regularFileBytes(data, InputErrorSource(data.string()));
}

// MetaIO reads NDims values for each later array key and NDims x NDims for TransformMatrix,
// trusting the count: "NDims = 100000" kept it reading for minutes (found by
// fuzz_metaimage_reader). An image has 1 to 4 dimensions.
void checkDimensionCount(std::string_view value, const InputErrorSource& err) {
    int count = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), count);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && (count < 1 || count > 4))) {
        err.fail("NDims", "1 to 4 dimensions", quoteFound(value));
    }
}

bool isCompressedNrrdEncoding(std::string_view encoding) {
    return encoding == "gzip" || encoding == "gz" || encoding == "bzip2" || encoding == "bz2";
}

}  // namespace

VoxelData nrrdVoxelData(const std::filesystem::path& path, const InputErrorSource& err) {
    const std::uint64_t fileBytes = regularFileBytes(path, err);
    const std::string head = readHead(path, fileBytes);
    if (!head.starts_with("NRRD000")) {
        err.fail("line 1", "the NRRD magic 'NRRD000N'", quoteFound(head.substr(0, 8)));
    }
    VoxelData data;
    std::string encoding = "raw", dataFile;
    std::size_t pos = 0;
    while (pos < head.size()) {
        const std::size_t end = std::min(head.find('\n', pos), head.size());
        const std::string_view line = trimmed(std::string_view(head).substr(pos, end - pos));
        pos = end + 1;
        if (line.empty()) {
            break;  // the blank line before attached data
        }
        const std::size_t colon = line.find(':');
        if (line.starts_with('#') || colon == std::string_view::npos) {
            continue;
        }
        const std::string key = lowerCase(trimmed(line.substr(0, colon)));
        const std::string_view value = trimmed(line.substr(colon + 1));
        if (key == "encoding") {
            encoding = lowerCase(value);
        } else if (key == "data file" || key == "datafile") {
            dataFile = std::string(value);
        }
    }
    data.compressed = isCompressedNrrdEncoding(encoding);
    data.gzip = encoding == "gzip" || encoding == "gz";
    data.file = dataFile.empty() ? path : path.parent_path() / dataFile;
    data.offset = dataFile.empty() ? std::min<std::uint64_t>(pos, fileBytes) : 0;
    data.availableBytes =
        dataFile.empty() ? fileBytes - data.offset : detachedBytes(path, dataFile, err);
    // Text voxels take two characters at least ("0 ") and eight bytes at most once parsed.
    if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
        data.availableBytes *= 4;
    }
    return data;
}

VoxelData metaImageVoxelData(const std::filesystem::path& path, const InputErrorSource& err) {
    const std::uint64_t fileBytes = regularFileBytes(path, err);
    const std::string head = readHead(path, fileBytes);
    VoxelData data;
    bool dimensionCountSeen = false;
    std::size_t pos = 0;
    while (pos < head.size()) {
        const std::size_t end = std::min(head.find('\n', pos), head.size());
        const std::string_view line = std::string_view(head).substr(pos, end - pos);
        pos = end + 1;
        const std::size_t equals = line.find('=');
        if (equals == std::string_view::npos) {
            // MetaIO reads a key up to its '=' across lines, and one such header made it loop
            // for ever in MET_Read (fuzz_metaimage_reader): every line must be "Key = Value".
            if (!trimmed(line).empty()) {
                std::string found(1, '\'');  // appended, not +: GCC 12 warns on that concat
                found.append(trimmed(line)).push_back('\'');
                err.fail("header", "'Key = Value' lines", found);
            }
            continue;
        }
        const std::string key = lowerCase(trimmed(line.substr(0, equals)));
        const std::string_view value = trimmed(line.substr(equals + 1));
        if (key == "compresseddata") {
            // MetaIO takes any value starting with T as true, and then loops for ever on a
            // "Trun" header over a short stream (found by fuzz_metaimage_reader): only the two
            // words it writes are accepted, so that every compressed stream is checked first.
            const std::string flag = lowerCase(value);
            if (flag != "true" && flag != "false") {
                err.fail("header", "CompressedData = True or False",
                         "CompressedData = " + std::string(value));
            }
            data.compressed = flag == "true";
        } else if (key == "ndims") {
            checkDimensionCount(value, err);
            dimensionCountSeen = true;
        } else if (key == "elementdatafile") {  // always the last key of the header
            if (!dimensionCountSeen) {
                err.fail("header", "an NDims line", "none before ElementDataFile");
            }
            const bool local = lowerCase(value) == "local";
            data.gzip = data.compressed;  // MetaIO writes zlib streams
            data.file = local ? path : path.parent_path() / std::string(value);
            data.offset = local ? std::min<std::uint64_t>(pos, fileBytes) : 0;
            data.availableBytes = local ? fileBytes - data.offset : detachedBytes(path, value, err);
            return data;
        }
    }
    err.fail("header", "an ElementDataFile line", "none in the header");
}

}  // namespace voxscope::core::medical
