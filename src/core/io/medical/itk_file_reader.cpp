// The one file of Voxscope that includes ITK: NRRD and MetaImage through ITK's ImageIO classes,
// read straight into a buffer of the file's voxel type (no itk::Image, no pipeline).
#include <itkMetaImageIO.h>
#include <itkNrrdImageIO.h>

#include <iostream>
#include <sstream>
#include <vector>

#include "core/io/medical/deflate_check.h"
#include "core/io/medical/format_readers.h"
#include "core/io/medical/header_scan.h"
#include "core/io/medical/regular_file.h"
#include "core/io/medical/size_guard.h"
#include "core/io/medical/voxel_storage.h"

namespace voxscope::core::medical {

namespace {

// MetaIO writes its complaints to std::cerr; the CLI's contract is one line of error, ours.
class SilencedStandardError {
public:
    SilencedStandardError() : m_saved(std::cerr.rdbuf(m_sink.rdbuf())) {}
    ~SilencedStandardError() { std::cerr.rdbuf(m_saved); }
    SilencedStandardError(const SilencedStandardError&) = delete;
    SilencedStandardError& operator=(const SilencedStandardError&) = delete;

private:
    std::ostringstream m_sink;
    std::streambuf* m_saved;
};

// ITK's descriptions run over several lines, from the general ("ITK ERROR: NrrdImageIO(0x...):
// Read: Error reading FILE") to the cause ("[nrrd] _nrrdEncodingGzip_read: expected 2801664
// bytes but received 131035"): the message keeps the last, without the library's prefixes,
// printable and short.
std::string reasonOf(const itk::ExceptionObject& e) {
    std::istringstream lines(e.GetDescription());
    std::string reason = "an error without a description";
    for (std::string line; std::getline(lines, line);) {
        if (line.find_first_not_of(" \t\r") != std::string::npos) {
            reason = line;
        }
    }
    if (reason.starts_with('[') && reason.find("] ") != std::string::npos) {
        reason.erase(0, reason.find("] ") + 2);
    }
    if (const std::size_t colon = reason.find("): ");
        reason.find("ERROR: ") < colon && colon != std::string::npos) {
        reason.erase(0, colon + 3);
    }
    std::erase_if(reason, [](char c) { return c < 0x20 || c > 0x7e; });
    constexpr std::size_t kShown = 160;
    return reason.size() > kShown ? reason.substr(0, kShown) + "..." : reason;
}

FileVoxelType voxelTypeOf(const itk::ImageIOBase& io, const InputErrorSource& err) {
    using C = itk::IOComponentEnum;
    const C component = io.GetComponentType();
    const bool isFloat = component == C::FLOAT || component == C::DOUBLE;
    const bool isSigned = component == C::CHAR || component == C::SHORT || component == C::INT ||
                          component == C::LONG || component == C::LONGLONG;
    switch (io.GetComponentSize()) {
        case 1:
            return isSigned ? FileVoxelType::Int8 : FileVoxelType::UInt8;
        case 2:
            return isSigned ? FileVoxelType::Int16 : FileVoxelType::UInt16;
        case 4:
            return isFloat ? FileVoxelType::Float32
                           : (isSigned ? FileVoxelType::Int32 : FileVoxelType::UInt32);
        case 8:
            return isFloat ? FileVoxelType::Float64
                           : (isSigned ? FileVoxelType::Int64 : FileVoxelType::UInt64);
        default:
            break;
    }
    err.fail("header", "a scalar voxel type of 1, 2, 4 or 8 bytes",
             itk::ImageIOBase::GetComponentTypeAsString(component));
}

// Up to 3 spatial axes of the header; a 4th (time) is read and all but its first volume
// dropped, said in the notes.
struct Grid {
    std::vector<std::uint64_t> dims;  // every axis of the file
    glm::ivec3 dims3{1};
    glm::vec3 spacing{1.0f};
    PatientPlacement placement;
};

Grid gridOf(const itk::ImageIOBase& io, const InputErrorSource& err) {
    const unsigned axes = io.GetNumberOfDimensions();
    if (axes < 1 || axes > 4) {
        err.fail("header", "2, 3 or 4 dimensions", std::to_string(axes));
    }
    Grid grid;
    for (unsigned a = 0; a < axes; ++a) {
        grid.dims.push_back(io.GetDimensions(a));
    }
    for (unsigned a = 0; a < std::min(axes, 3u); ++a) {
        grid.dims3[int(a)] = int(std::min<std::uint64_t>(io.GetDimensions(a), 1u << 30));
        const double spacing = io.GetSpacing(a);
        if (!(spacing > 0.0) || !std::isfinite(spacing)) {
            err.fail("header", "positive spacings", std::to_string(spacing));
        }
        grid.spacing[int(a)] = float(spacing);
        grid.placement.origin[int(a)] = io.GetOrigin(a);
        const std::vector<double> direction = io.GetDirection(a);
        for (unsigned r = 0; r < std::min<std::size_t>(direction.size(), 3); ++r) {
            grid.placement.axes[int(a)][int(r)] = direction[r];
        }
    }
    return grid;
}

itk::ImageIOBase::Pointer makeIo(const std::string& format) {
    if (format == "nrrd") {
        return itk::NrrdImageIO::New().GetPointer();
    }
    return itk::MetaImageIO::New().GetPointer();
}

void setWholeRegion(itk::ImageIOBase& io, const Grid& grid) {
    itk::ImageIORegion region(unsigned(grid.dims.size()));
    for (unsigned a = 0; a < grid.dims.size(); ++a) {
        region.SetIndex(a, 0);
        region.SetSize(a, grid.dims[a]);
    }
    io.SetIORegion(region);
}

MedicalVolume readWithItk(const std::filesystem::path& path, const std::string& format,
                          const InputErrorSource& err) {
    const VoxelData data =
        format == "nrrd" ? nrrdVoxelData(path, err) : metaImageVoxelData(path, err);
    const SilencedStandardError quiet;
    const itk::ImageIOBase::Pointer io = makeIo(format);
    io->SetFileName(path.string());
    try {
        io->ReadImageInformation();
    } catch (const itk::ExceptionObject& e) {
        err.fail("header", "a readable " + format + " header", reasonOf(e));
    }
    if (io->GetNumberOfComponents() != 1) {
        err.fail("header", "one value a voxel",
                 std::to_string(io->GetNumberOfComponents()) + " components");
    }
    const FileVoxelType type = voxelTypeOf(*io, err);
    const Grid grid = gridOf(*io, err);
    const std::uint64_t bytes = claimedBytes(grid.dims, fileVoxelBytes(type), err);
    checkClaimFits(bytes, data.availableBytes, data.compressed, err);
    // MetaIO reads a corrupt or short stream without complaint, and ITK's NrrdIO leaks its
    // buffers on one: both are refused before ITK reads them.
    if (data.gzip) {
        checkDeflateStream(data.file, data.offset, bytes, InputErrorSource(data.file.string()));
    }

    std::vector<std::byte> voxels(bytes);
    setWholeRegion(*io, grid);
    try {
        io->Read(voxels.data());
    } catch (const itk::ExceptionObject& e) {
        err.fail("voxel data", std::to_string(bytes) + " bytes of voxels", reasonOf(e));
    }
    StoredVoxels stored = storeVoxels(voxels, type, grid.dims3, grid.spacing, {});
    stored.volume.setPatient(grid.placement);
    MedicalVolume result{std::move(stored.volume), {}};
    result.facts.format = format;
    result.facts.voxelType = std::string(fileVoxelTypeName(type));
    result.facts.precision = std::move(stored.precision);
    if (grid.dims.size() == 4 && grid.dims[3] > 1) {
        result.facts.notes.push_back("4D file: the first of its " + std::to_string(grid.dims[3]) +
                                     " volumes is shown");
    }
    return result;
}

}  // namespace

MedicalVolume readItkFile(const std::filesystem::path& path, const std::string& format) {
    const InputErrorSource err(path.string());
    try {
        return readWithItk(path, format, err);
    } catch (const itk::ExceptionObject& e) {
        // Any other ITK call that refuses the file (an unknown voxel type, say).
        err.fail("", "a readable " + format + " file", reasonOf(e));
    }
}

}  // namespace voxscope::core::medical
