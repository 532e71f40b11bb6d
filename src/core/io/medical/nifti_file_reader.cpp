// NIfTI-1 and NIfTI-2 through libnifti2 (the only file that includes it): ITK 5.2 reads no
// NIfTI-2, and one library for both keeps their geometry the same.
#include <nifti2_io.h>
#include <zlib.h>

#include <cmath>
#include <memory>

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
    switch (image.datatype) {
        case DT_UINT8:
            return FileVoxelType::UInt8;
        case DT_INT8:
            return FileVoxelType::Int8;
        case DT_UINT16:
            return FileVoxelType::UInt16;
        case DT_INT16:
            return FileVoxelType::Int16;
        case DT_UINT32:
            return FileVoxelType::UInt32;
        case DT_INT32:
            return FileVoxelType::Int32;
        case DT_UINT64:
            return FileVoxelType::UInt64;
        case DT_INT64:
            return FileVoxelType::Int64;
        case DT_FLOAT32:
            return FileVoxelType::Float32;
        case DT_FLOAT64:
            return FileVoxelType::Float64;
        default:
            break;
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

// NIfTI-2 headers are 540 bytes long and say so in their first field (NIfTI-1's say 348); zlib
// reads plain and gzip files alike. libnifti's nifti_type does not tell the two apart.
bool hasNifti2Header(const std::filesystem::path& path) {
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file) {
        return false;
    }
    unsigned char size[4] = {};
    const int read = gzread(file, size, sizeof size);
    gzclose(file);
    const std::uint32_t little =
        size[0] | size[1] << 8 | size[2] << 16 | std::uint32_t(size[3]) << 24;
    const std::uint32_t big = size[3] | size[2] << 8 | size[1] << 16 | std::uint32_t(size[0]) << 24;
    return read == 4 && (little == 540 || big == 540);
}

}  // namespace

MedicalVolume readNiftiFile(const std::filesystem::path& path) {
    const InputErrorSource err(path.string());
    const std::uint64_t fileBytes = regularFileBytes(path, err);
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
    if (nifti_image_load(image.get()) != 0 || !image->data) {
        err.fail(
            "voxel data", std::to_string(bytes) + " bytes of voxels",
            compressed ? "a gzip stream that ends early or is corrupt" : "a file that ends early");
    }
    const glm::ivec3 dims3{int(dims[0]), int(dims.size() > 1 ? dims[1] : 1),
                           int(dims.size() > 2 ? dims[2] : 1)};
    const std::span<const std::byte> voxels(static_cast<const std::byte*>(image->data), bytes);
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
    if (hasNifti2Header(path)) {
        result.facts.notes.push_back("NIfTI-2 header");
    }
    return result;
}

}  // namespace voxscope::core::medical
