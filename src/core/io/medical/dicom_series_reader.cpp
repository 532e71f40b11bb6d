// DICOM series through GDCM: dicom_folder_scan.cpp reads the headers and splits them into
// stacks, dicom_series.cpp orders one, dicom_pixel_decoding.cpp decodes each image through GDCM
// (native, deflated, RLE, JPEG, JPEG-LS, JPEG 2000): 8- and 16-bit images straight into the
// volume, others into one buffer of the file's voxel type.
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "core/base/check.h"
#include "core/io/medical/dicom_folder_scan.h"
#include "core/io/medical/dicom_pixel_decoding.h"
#include "core/io/medical/dicom_series.h"
#include "core/io/medical/format_readers.h"
#include "core/io/medical/regular_file.h"
#include "core/io/medical/size_guard.h"
#include "core/io/medical/voxel_storage.h"

namespace voxscope::core::medical {

namespace {

const gdcm::Tag kPixelData(0x7fe0, 0x0010);

// Image codecs (JPEG-LS, JPEG 2000, RLE) can shrink a flat image far more than deflate: a
// compressed image may claim at most this many times its file's size before we allocate.
constexpr std::uint64_t kMaxCodecRatio = 65536;

// What every image of the series must agree on, taken from the first.
struct ImageFormat {
    FileVoxelType type = FileVoxelType::UInt16;
    DicomCells cells;
    std::uint64_t bytes = 0;  // one image file's voxels (all its frames), as decoded
    glm::uvec3 dims{0};
    DataUnits units;
};

ImageFormat formatOf(const gdcm::Image& image, const std::string& file) {
    ImageFormat format;
    format.cells = cellsOf(image, file);
    format.type = format.cells.type;
    const unsigned* dims = image.GetDimensions();
    format.dims = {dims[0], dims[1], image.GetNumberOfDimensions() > 2 ? dims[2] : 1u};
    const std::uint64_t grid[3] = {format.dims.x, format.dims.y, format.dims.z};
    format.bytes = claimedBytes(grid, fileVoxelBytes(format.type), InputErrorSource(file));
    format.units = {image.GetIntercept(), image.GetSlope()};
    return format;
}

// Reads one image into destination (format.bytes of it). GDCM, like ITK, takes a file whose
// pixel data is cut short without complaint, so the stored length is checked here.
void readImage(const gdcm::ImageReader& reader, const ImageFormat& format,
               std::span<std::byte> destination, const std::string& file) {
    const InputErrorSource err(file);
    const gdcm::Image& image = reader.GetImage();
    const std::uint64_t fileBytes = regularFileBytes(file, err);
    const gdcm::DataElement& pixels = image.GetDataElement();
    const bool encapsulated = pixels.GetSequenceOfFragments() != nullptr;
    const bool deflated =
        image.GetTransferSyntax() == gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian;
    // What the cells take in the file (one-bit cells packed), which the file must hold.
    const std::uint64_t stored =
        cellBytes(format.cells, format.bytes / fileVoxelBytes(format.type));
    if (const gdcm::ByteValue* value = pixels.GetByteValue()) {
        if (value->GetLength() < stored) {
            err.fail("pixel data", std::to_string(stored) + " bytes",
                     std::to_string(value->GetLength()) + " (the file is cut short)");
        }
    }
    checkClaimFits(stored,
                   encapsulated ? fileBytes * (kMaxCodecRatio / kMaxDeflateRatio) : fileBytes,
                   encapsulated || deflated, err);
    if (!decodeCells(image, format.cells, destination)) {
        err.fail("pixel data", "an image GDCM decodes (" + std::to_string(format.bytes) + " bytes)",
                 "one it cannot (transfer syntax " +
                     std::string(image.GetTransferSyntax().GetString()) + ")");
    }
}

// Whether another image of the series has the named file's ImagePositionPatient.
bool sharesItsPosition(const std::vector<DicomSlice>& slices, const std::filesystem::path& path) {
    const auto named = std::find_if(slices.begin(), slices.end(), [&](const DicomSlice& s) {
        return std::filesystem::equivalent(s.file, path);
    });
    return named != slices.end() &&
           std::count_if(slices.begin(), slices.end(),
                         [&](const DicomSlice& s) { return s.position == named->position; }) > 1;
}

struct PixelElement {
    std::uint64_t valueOffset = 0;  // where the value starts in the file
    std::uint32_t length = 0;       // 0xffffffff: undefined (encapsulated fragments)
};

std::uint32_t lengthField(const unsigned char* bytes, int size, bool bigEndian) {
    std::uint32_t value = 0;
    for (int i = 0; i < size; ++i) {
        value |= std::uint32_t(bytes[bigEndian ? size - 1 - i : i]) << (8 * i);
    }
    return value;
}

// The pixel data element, its value skipped: GDCM stops right after its length field (the
// last 4 bytes before the value, in every transfer syntax: pixel data is OB, OW or implicit).
// None in a deflated data set, where GDCM's position lies in the inflated stream, not the file;
// GDCM reads such a stream whole and refuses one that is cut short.
std::optional<PixelElement> pixelElementOf(const std::string& file, const InputErrorSource& err) {
    gdcm::Reader header;
    header.SetFileName(file.c_str());
    if (!header.ReadUpToTag(kPixelData, {kPixelData})) {
        err.fail("pixel data", "a DICOM header and a pixel data element", "none GDCM reads");
    }
    if (header.GetFile().GetHeader().GetDataSetTransferSyntax() ==
        gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian) {
        return std::nullopt;
    }
    // The element's 8 (implicit) or 12 (explicit) header bytes end at the value.
    const std::uint64_t valueOffset = header.GetStreamCurrentPosition();
    std::string head(12, '\0');
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(valueOffset - std::min<std::uint64_t>(valueOffset, 12)));
    in.read(head.data(), std::streamsize(head.size()));
    const auto tagAt = [&](std::size_t at) {
        const std::string_view tag = std::string_view(head).substr(at, 4);
        using namespace std::string_view_literals;  // the tag holds a zero byte
        return tag == "\xe0\x7f\x10\x00"sv || tag == "\x7f\xe0\x00\x10"sv;
    };
    if (valueOffset < 12 || in.gcount() != 12 || !(tagAt(0) || tagAt(4))) {
        err.fail("pixel data", "a pixel data element", "none (the file ends before one)");
    }
    const auto* field = reinterpret_cast<const unsigned char*>(head.data() + 8);
    const bool bigEndian = header.GetFile().GetHeader().GetDataSetTransferSyntax().GetSwapCode() ==
                           gdcm::SwapCode::BigEndian;
    return PixelElement{valueOffset, lengthField(field, 4, bigEndian)};
}

// Whether the last kilobyte after offset holds the sequence delimiter (FFFE,E0DD) that ends
// encapsulated fragments: a file cut inside them has none.
bool endsFragments(const std::string& file, std::uint64_t offset, std::uint64_t fileBytes) {
    const std::uint64_t start =
        std::max(offset, fileBytes - std::min<std::uint64_t>(fileBytes, 1024));
    std::string tail(fileBytes - start, '\0');
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(start));
    in.read(tail.data(), std::streamsize(tail.size()));
    return tail.find("\xfe\xff\xdd\xe0") != std::string::npos ||
           tail.find("\xff\xfe\xe0\xdd") != std::string::npos;
}

// GDCM asserts (aborting the program) on some files cut inside their pixel data and reads
// others short without complaint, as ITK does: the pixel data element is checked against the
// file before GDCM reads it.
void checkPixelDataInFile(const std::string& file, std::uint64_t fileBytes,
                          const InputErrorSource& err) {
    const std::optional<PixelElement> element = pixelElementOf(file, err);
    if (!element) {
        return;
    }
    if (element->length == 0xffffffffu) {
        if (!endsFragments(file, element->valueOffset, fileBytes)) {
            err.fail("pixel data", "compressed fragments ending in a sequence delimiter",
                     "the file ending inside them (cut short)");
        }
    } else if (element->valueOffset + element->length > fileBytes) {
        err.fail("pixel data", std::to_string(element->length) + " bytes",
                 std::to_string(fileBytes - std::min(element->valueOffset, fileBytes)) +
                     " (the file is cut short)");
    }
}

// gdcm::ImageReader::Read reads the whole file, and when an element after the pixel data is
// cut short it retries in a compatibility mode that asserts (aborting the program): this one
// stops at the end of the pixel data, then builds the image as Read does.
class UpToPixelDataReader : public gdcm::ImageReader {
public:
    bool readUpToPixelData() {
        if (!ReadUpToTag(kPixelData)) {
            return false;
        }
        PixelData->SetTransferSyntax(F->GetHeader().GetDataSetTransferSyntax());
        gdcm::MediaStorage storage;
        storage.SetFromFile(*F);
        return gdcm::MediaStorage::IsImage(storage) ? ReadImage(storage) : ReadACRNEMAImage();
    }
};

bool readHeaderAndPixels(UpToPixelDataReader& reader, const std::string& file) {
    checkPixelDataInFile(file, regularFileBytes(file, InputErrorSource(file)),
                         InputErrorSource(file));
    reader.SetFileName(file.c_str());
    return reader.readUpToPixelData();
}

// Reads every image of the stack into one buffer for the whole series (format.bytes an image,
// in stack order), which destinationFor gives once the first image's format is known.
void readStack(const SliceStack& stack, ImageFormat& format, const LoadProgress& progress,
               const std::function<std::span<std::byte>(const ImageFormat&)>& destinationFor) {
    std::span<std::byte> voxels;
    for (std::size_t i = 0; i < stack.slices.size(); ++i) {
        if (progress && !progress(double(i) / double(stack.slices.size()))) {
            throw LoadCancelled();
        }
        const std::string& file = stack.slices[i].file;
        UpToPixelDataReader reader;
        if (!readHeaderAndPixels(reader, file)) {
            InputErrorSource(file).fail("", "a readable DICOM image", "a file GDCM cannot read");
        }
        const ImageFormat mine = formatOf(reader.GetImage(), file);
        if (i == 0) {
            format = mine;
            voxels = destinationFor(format);
            VOXSCOPE_CHECK(voxels.size() == format.bytes * stack.slices.size());
        } else if (mine.type != format.type || mine.bytes != format.bytes ||
                   !(mine.units == format.units)) {
            InputErrorSource(file).fail(
                "", "the voxel type, size and rescale of the series' first image",
                "different ones");
        }
        readImage(reader, format, voxels.subspan(i * format.bytes, format.bytes), file);
    }
}

std::vector<SeriesSummary> summariesOf(const std::vector<DicomStack>& stacks) {
    std::vector<SeriesSummary> summaries;
    for (const DicomStack& stack : stacks) {
        summaries.push_back(stack.summary);
    }
    return summaries;
}

}  // namespace

std::vector<SeriesSummary> findDicomSeries(const std::filesystem::path& path) {
    return summariesOf(scanDicomStacks(path, InputErrorSource(path.string())));
}

MedicalVolume readDicomSeries(const std::filesystem::path& path,
                              const MedicalReadOptions& options) {
    const InputErrorSource err(path.string());
    const bool folder = std::filesystem::is_directory(path);
    if (!folder) {
        regularFileBytes(path, err);
    }
    const std::vector<DicomStack> stacks = scanDicomStacks(path, err);
    const DicomStack& chosen =
        chosenStack(stacks, options.seriesUid, folder ? std::filesystem::path() : path, err);
    const std::string& uid = chosen.summary.uid;
    std::vector<DicomSlice> slices = chosen.slices;
    std::vector<std::string> notes;
    if (!folder && sharesItsPosition(slices, path)) {
        // Copies of one image (one slice in several encodings, say): the file named is shown.
        notes.push_back("several images of series " + uid + " lie at this file's position; " +
                        "this file alone is shown");
        std::erase_if(slices, [&](const DicomSlice& s) {
            return !std::filesystem::equivalent(s.file, path);
        });
    }
    const SliceStack stack = stackSlices(std::move(slices), err);
    // 8- and 16-bit images are decoded straight into the volume and shifted there; wider or
    // float ones into a buffer of their own type, which storeVoxels maps onto 16 bits.
    ImageFormat format;
    glm::ivec3 dims{0};
    std::optional<Volume> direct;
    std::vector<std::byte> voxels;
    readStack(stack, format, options.progress, [&](const ImageFormat& first) {
        dims = glm::ivec3(int(first.dims.x), int(first.dims.y),
                          int(first.dims.z * stack.slices.size()));
        if (storesInPlace(first.type)) {
            direct.emplace(dims, glm::vec3(stack.spacing), inPlaceStorage(first.type));
            return direct->bytes();
        }
        voxels.resize(first.bytes * stack.slices.size());
        return std::span<std::byte>(voxels);
    });
    StoredVoxels stored =
        direct ? storeInPlace(std::move(*direct), format.type, format.units)
               : storeVoxels(voxels, format.type, dims, glm::vec3(stack.spacing), format.units);
    stored.volume.setPatient(stack.placement);
    MedicalVolume result{std::move(stored.volume), {}};
    result.facts.format = "dicom";
    result.facts.voxelType = std::string(fileVoxelTypeName(format.type));
    result.facts.precision = std::move(stored.precision);
    result.facts.series = summariesOf(stacks);
    result.facts.notes = std::move(notes);
    return result;
}

}  // namespace voxscope::core::medical
