// NIfTI-1 and NIfTI-2 through libnifti2 (the only file that includes it): ITK 5.2 reads no
// NIfTI-2, and one library for both keeps their geometry the same.
#include <nifti2_io.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "core/io/medical/format_readers.h"
#include "core/io/medical/regular_file.h"
#include "core/io/medical/size_guard.h"
#include "core/io/medical/voxel_storage.h"

namespace voxscope::core::medical {

namespace {

struct FreeNifti {
    void operator()(nifti_image* image) const { nifti_image_free(image); }
};
using NiftiImage = std::unique_ptr<nifti_image, FreeNifti>;

FileVoxelType voxelTypeOf(const nifti_image& image, const InputErrorSource& err) {
    constexpr std::array<std::pair<int, FileVoxelType>, 10> kTypes{{
        {DT_UINT8, FileVoxelType::UInt8},
        {DT_INT8, FileVoxelType::Int8},
        {DT_UINT16, FileVoxelType::UInt16},
        {DT_INT16, FileVoxelType::Int16},
        {DT_UINT32, FileVoxelType::UInt32},
        {DT_INT32, FileVoxelType::Int32},
        {DT_UINT64, FileVoxelType::UInt64},
        {DT_INT64, FileVoxelType::Int64},
        {DT_FLOAT32, FileVoxelType::Float32},
        {DT_FLOAT64, FileVoxelType::Float64},
    }};
    for (const auto& [code, type] : kTypes) {
        if (image.datatype == code) {
            return type;
        }
    }
    err.fail("header", "a scalar voxel type (integers of 8 to 64 bits, float32, float64)",
             nifti_datatype_string(image.datatype));
}

// The voxel-to-patient matrix as ITK 5.2 takes it: the qform when it has a code, else the sform
// when that has one, else the qform libnifti made from pixdim alone. NIfTI is RAS; ITK's LPS
// negates x and y.
PatientPlacement placementOf(const nifti_image& image) {
    const nifti_dmat44& m =
        image.qform_code == NIFTI_XFORM_UNKNOWN && image.sform_code != NIFTI_XFORM_UNKNOWN
            ? image.sto_xyz
            : image.qto_xyz;
    constexpr double kRasToLps[3] = {-1.0, -1.0, 1.0};
    PatientPlacement placement;
    for (int c = 0; c < 3; ++c) {
        glm::dvec3 column;
        for (int r = 0; r < 3; ++r) {
            column[r] = kRasToLps[r] * m.m[r][c];
        }
        const double length = glm::length(column);
        placement.axes[c] = length > 0.0 ? column / length : glm::dvec3(c == 0, c == 1, c == 2);
        placement.origin[c] = kRasToLps[c] * m.m[c][3];
    }
    return placement;
}

glm::vec3 spacingOf(const nifti_image& image, const InputErrorSource& err) {
    const double spacing[3] = {std::abs(image.dx), std::abs(image.dy), std::abs(image.dz)};
    glm::vec3 result;
    for (int a = 0; a < 3; ++a) {
        // A missing pixdim (0) means 1 mm, as ITK reads it; a non-finite one is an error.
        if (!std::isfinite(spacing[a])) {
            err.fail("header", "finite voxel sizes (pixdim)", std::to_string(spacing[a]));
        }
        result[a] = spacing[a] > 0.0 ? float(spacing[a]) : 1.0f;
    }
    return result;
}

NiftiImage readHeader(const std::filesystem::path& path, const InputErrorSource& err) {
    nifti_set_debug_level(0);  // libnifti's messages go to stderr; ours is the one line
    NiftiImage image(nifti_image_read(path.c_str(), 0));
    if (!image) {
        err.fail("header", "a NIfTI-1 or NIfTI-2 header", "none that libnifti2 reads");
    }
    return image;
}

DataUnits unitsOf(const nifti_image& image) {
    // scl_slope 0 means no scaling (the NIfTI standard).
    if (image.scl_slope != 0.0 && std::isfinite(image.scl_slope) &&
        std::isfinite(image.scl_inter)) {
        return {image.scl_inter, image.scl_slope};
    }
    return {};
}

// The header's first bytes, through zlib (which reads plain and gzip files alike).
std::string headerBytes(const std::filesystem::path& path) {
    constexpr int kNifti2HeaderBytes = 540;
    std::string bytes(kNifti2HeaderBytes, '\0');
    gzFile file = gzopen(path.c_str(), "rb");
    const int read = file ? gzread(file, bytes.data(), unsigned(bytes.size())) : 0;
    if (file) {
        gzclose(file);
    }
    bytes.resize(std::size_t(std::max(read, 0)));
    return bytes;
}

template <class T>
T fieldAt(const std::string& bytes, std::size_t at, bool swapped) {
    T value{};
    if (at + sizeof(T) <= bytes.size()) {
        std::memcpy(&value, bytes.data() + at, sizeof(T));
        if (swapped) {
            auto* raw = reinterpret_cast<unsigned char*>(&value);
            std::reverse(raw, raw + sizeof(T));
        }
    }
    return value;
}

// The voxels as the file holds them, in native byte order; fewer bytes where the file or its
// gzip stream ends early. Read here, not by nifti_image_load, which sets NaN and infinite
// floats to 0: NaN is no data, which storeVoxels keeps apart.
std::vector<std::byte> voxelBytes(const nifti_image& image, std::uint64_t bytes, bool compressed) {
    znzFile file = znzopen(image.iname, "rb", compressed ? 1 : 0);
    if (znz_isnull(file)) {
        return {};
    }
    std::vector<std::byte> voxels(bytes);
    const bool placed = znzseek(file, std::max<std::int64_t>(0, image.iname_offset), SEEK_SET) >= 0;
    const std::size_t got = placed ? znzread(voxels.data(), 1, bytes, file) : 0;
    znzclose(file);
    voxels.resize(got);
    if (image.byteorder != nifti_short_order() && image.swapsize > 1) {
        nifti_swap_Nbytes(std::int64_t(got) / image.swapsize, image.swapsize, voxels.data());
    }
    return voxels;
}

struct HeaderKind {
    bool nifti2 = false;
    bool swapped = false;
};

// Checks the fields libnifti2 complains about on stderr (it prints "** ERROR" lines whatever
// its debug level), so that a bad header gives our one line only: the header size (348 for
// NIfTI-1, 540 for NIfTI-2, in either byte order), the grid (1 to 7 axes, none empty) and a
// scalar voxel type.
HeaderKind checkHeader(const std::filesystem::path& path, const InputErrorSource& err) {
    const std::string bytes = headerBytes(path);
    const std::int32_t size = fieldAt<std::int32_t>(bytes, 0, false);
    const std::int32_t swappedSize = fieldAt<std::int32_t>(bytes, 0, true);
    HeaderKind kind;
    kind.nifti2 = size == 540 || swappedSize == 540;
    kind.swapped = swappedSize == 348 || swappedSize == 540;
    if (!kind.nifti2 && size != 348 && swappedSize != 348) {
        err.fail("header", "a NIfTI header (sizeof_hdr 348 or 540)",
                 bytes.size() >= 4 ? "sizeof_hdr " + std::to_string(size)
                 : path.string().ends_with(".gz")
                     ? std::string("a gzip stream that is corrupt or holds under 4 bytes")
                     : "a file of " + std::to_string(bytes.size()) + " bytes");
    }
    std::int64_t dim[8];
    for (int a = 0; a < 8; ++a) {
        dim[a] = kind.nifti2 ? fieldAt<std::int64_t>(bytes, 16 + 8 * a, kind.swapped)
                             : fieldAt<std::int16_t>(bytes, 40 + 2 * a, kind.swapped);
    }
    if (dim[0] < 1 || dim[0] > 7) {
        err.fail("header", "dim[0] from 1 to 7", std::to_string(dim[0]));
    }
    for (int a = 1; a <= dim[0]; ++a) {
        if (dim[a] < 1) {
            err.fail("header", "dim[1..dim[0]] of at least 1",
                     "dim[" + std::to_string(a) + "] = " + std::to_string(dim[a]));
        }
    }
    const std::int16_t datatype = fieldAt<std::int16_t>(bytes, kind.nifti2 ? 12 : 70, kind.swapped);
    constexpr std::int16_t kScalarTypes[] = {DT_UINT8,   DT_INT8,   DT_UINT16, DT_INT16,
                                             DT_UINT32,  DT_INT32,  DT_UINT64, DT_INT64,
                                             DT_FLOAT32, DT_FLOAT64};
    if (std::find(std::begin(kScalarTypes), std::end(kScalarTypes), datatype) ==
        std::end(kScalarTypes)) {
        err.fail("header", "a scalar voxel type (integers of 8 to 64 bits, float32, float64)",
                 "datatype " + std::to_string(datatype));
    }
    return kind;
}

}  // namespace

MedicalVolume readNiftiFile(const std::filesystem::path& path) {
    const InputErrorSource err(path.string());
    const std::uint64_t fileBytes = regularFileBytes(path, err);
    const HeaderKind kind = checkHeader(path, err);
    const NiftiImage image = readHeader(path, err);
    const FileVoxelType type = voxelTypeOf(*image, err);
    std::vector<std::uint64_t> dims;
    for (int a = 1; a <= std::max<int>(1, int(image->dim[0])) && a <= 7; ++a) {
        dims.push_back(std::uint64_t(std::max<std::int64_t>(1, image->dim[a])));
    }
    const std::uint64_t bytes = claimedBytes(dims, fileVoxelBytes(type), err);
    const bool compressed = std::string_view(image->iname ? image->iname : "").ends_with(".gz");
    const std::uint64_t offset = std::uint64_t(std::max<std::int64_t>(0, image->iname_offset));
    checkClaimFits(bytes, compressed ? fileBytes : fileBytes - std::min(offset, fileBytes),
                   compressed, err);
    const std::vector<std::byte> voxels = voxelBytes(*image, bytes, compressed);
    if (voxels.size() != bytes) {
        err.fail(
            "voxel data", std::to_string(bytes) + " bytes of voxels",
            compressed ? "a gzip stream that ends early or is corrupt" : "a file that ends early");
    }
    const glm::ivec3 dims3{int(dims[0]), int(dims.size() > 1 ? dims[1] : 1),
                           int(dims.size() > 2 ? dims[2] : 1)};
    StoredVoxels stored = storeVoxels(voxels, type, dims3, spacingOf(*image, err), unitsOf(*image));
    stored.volume.setPatient(placementOf(*image));
    MedicalVolume result{std::move(stored.volume), {}};
    result.facts.format = "nifti";
    result.facts.voxelType = std::string(fileVoxelTypeName(type));
    result.facts.precision = std::move(stored.precision);
    const std::uint64_t volumes =
        bytes / (std::uint64_t(dims3.x) * dims3.y * dims3.z * std::uint64_t(fileVoxelBytes(type)));
    if (volumes > 1) {
        result.facts.notes.push_back("4D file: the first of its " + std::to_string(volumes) +
                                     " volumes is shown");
    }
    if (kind.nifti2) {
        result.facts.notes.push_back("NIfTI-2 header");
    }
    return result;
}

}  // namespace voxscope::core::medical
