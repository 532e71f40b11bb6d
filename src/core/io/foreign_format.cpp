#include "core/io/foreign_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>

namespace voxscope::core {

namespace {

// Analyze 7.5 and NIfTI-1 pair headers start with sizeof_hdr = 348 (in either byte order).
constexpr std::size_t kAnalyzeHeaderBytes = 348;

struct Signature {
    std::size_t offset;
    std::string_view bytes;
    const char* name;
};

// Magic numbers from each format's specification, most specific first.
const std::array<Signature, 11> kSignatures{{
    {0, std::string_view("\x89HDF\r\n\x1a\n", 8),
     "an HDF5 file (MINC 2, Imaris, BigDataViewer and others store volumes in HDF5)"},
    {0, std::string_view("CDF\x01", 4), "a NetCDF file (MINC 1 stores volumes in NetCDF)"},
    {0, std::string_view("CDF\x02", 4), "a NetCDF file (MINC 1 stores volumes in NetCDF)"},
    {0, std::string_view("\x1f\x8b", 2),
     "a gzip-compressed file (decompress it first; a gzipped NIfTI file is read when it is "
     "named .nii.gz)"},
    {0, std::string_view("PK\x03\x04", 4), "a ZIP archive (unpack it first)"},
    {0, std::string_view("\x89PNG", 4), "a PNG image (a 2D picture, not a volume)"},
    {0, std::string_view("\xff\xd8\xff", 3), "a JPEG image (a 2D picture, not a volume)"},
    {0, std::string_view("II*\0", 4),
     "a TIFF image (not read: convert the stack to NRRD or NIfTI)"},
    {0, std::string_view("MM\0*", 4),
     "a TIFF image (not read: convert the stack to NRRD or NIfTI)"},
    {0, std::string_view("%PDF", 4), "a PDF document"},
    {0, std::string_view("# === DATA DESCRIPTION FILE", 27),
     "a Philips PAR/REC header (not read: convert it to NIfTI, e.g. with dcm2niix)"},
}};

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

bool isAnalyzeHeader(std::string_view head) {
    if (head.size() < 4) {
        return false;
    }
    std::uint32_t little = 0;
    std::memcpy(&little, head.data(), 4);
    const std::uint32_t big =
        (little >> 24) | ((little >> 8) & 0xff00u) | ((little << 8) & 0xff0000u) | (little << 24);
    return little == kAnalyzeHeaderBytes || big == kAnalyzeHeaderBytes;
}

// A raw volume's first line is text ("X Y Z"); a control byte or a byte above ASCII before
// the first newline is a binary format's header.
bool startsWithBinary(std::string_view head) {
    const std::string_view line = head.substr(0, std::min(head.find('\n'), std::size_t(64)));
    return std::any_of(line.begin(), line.end(), [](char c) {
        const auto byte = static_cast<unsigned char>(c);
        return (byte < 0x20 && byte != '\t' && byte != '\r') || byte >= 0x7f;
    });
}

}  // namespace

std::optional<std::string> foreignFormatOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(kAnalyzeHeaderBytes, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(std::max<std::streamsize>(in.gcount(), 0)));
    for (const Signature& signature : kSignatures) {
        if (std::string_view(head)
                .substr(std::min(signature.offset, head.size()))
                .starts_with(signature.bytes)) {
            return signature.name;
        }
    }
    const std::string extension = lowerCase(path.extension().string());
    if (extension == ".hdr" && isAnalyzeHeader(head)) {
        return "an Analyze 7.5 or NIfTI-1 header of a .hdr/.img pair (not read as a pair: "
               "convert it to .nii)";
    }
    if (extension == ".par" || extension == ".rec") {
        return "a Philips PAR/REC file (not read: convert it to NIfTI, e.g. with dcm2niix)";
    }
    if (extension == ".mnc") {
        return "a MINC file (not read: convert it to NIfTI, e.g. with mnc2nii)";
    }
    if (startsWithBinary(head)) {
        return "a binary file of a kind Voxscope does not know (its first bytes are no header "
               "it reads)";
    }
    return std::nullopt;
}

}  // namespace voxscope::core
