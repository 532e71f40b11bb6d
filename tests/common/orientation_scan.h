#pragma once

// One small scan stored four ways (contracts section 5), for the orientation tests: NRRD with
// its voxel axes along LPS, MetaImage with them permuted, NIfTI in LAS (one axis flipped: a
// left-handed storage) and a DICOM series acquired sagittally with its files named out of
// order. 50 everywhere but a 2 x 2 x 2 block of 250 in the Right-Anterior-Superior corner.
#include <cstring>
#include <filesystem>
#include <functional>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "dicom_writer.h"
#include "test_files.h"

namespace voxscope::test::orientation {

// The scan: a grid of 8 x 6 x 5 voxels along the patient's Left, Posterior and Superior axes
// (indices a, b, c), 1, 1.5 and 2 mm apart, its first voxel centre at kOrigin (LPS, mm).
constexpr int kLeft = 8, kPosterior = 6, kSuperior = 5;
constexpr glm::dvec3 kSpacing{1.0, 1.5, 2.0};
constexpr glm::dvec3 kOrigin{-3.5, -4.0, 10.0};

inline std::uint8_t scanValue(int a, int b, int c) {
    const bool corner = a < 2 && b < 2 && c >= kSuperior - 2;
    return corner ? 250 : 50;
}

// Writes dims voxels, x fastest, each the scan's value at truth(i, j, k) = (a, b, c).
inline std::string voxelBytes(glm::ivec3 dims,
                              const std::function<glm::ivec3(int, int, int)>& truth) {
    std::string bytes;
    for (int k = 0; k < dims.z; ++k) {
        for (int j = 0; j < dims.y; ++j) {
            for (int i = 0; i < dims.x; ++i) {
                const glm::ivec3 abc = truth(i, j, k);
                bytes.push_back(char(scanValue(abc.x, abc.y, abc.z)));
            }
        }
    }
    return bytes;
}

// Voxel axes along L, P, S: the scan as it is.
inline std::filesystem::path writeNrrd(const ScratchDir& dir) {
    const std::string header =
        "NRRD0004\ntype: uchar\ndimension: 3\nspace: left-posterior-superior\nsizes: 8 6 5\n"
        "space directions: (1,0,0) (0,1.5,0) (0,0,2)\nspace origin: (-3.5,-4,10)\n"
        "endian: little\nencoding: raw\n\n";
    return dir.write("scan.nrrd",
                     header + voxelBytes({kLeft, kPosterior, kSuperior},
                                         [](int i, int j, int k) { return glm::ivec3(i, j, k); }));
}

// Voxel axes along S, L, P (a rotation of the first storage's).
inline std::filesystem::path writeMetaImage(const ScratchDir& dir) {
    const std::string header =
        "ObjectType = Image\nNDims = 3\nDimSize = 5 8 6\nElementSpacing = 2 1 1.5\n"
        "Offset = -3.5 -4 10\nTransformMatrix = 0 0 1 1 0 0 0 1 0\nAnatomicalOrientation = SLP\n"
        "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
    return dir.write("scan.mha",
                     header + voxelBytes({kSuperior, kLeft, kPosterior},
                                         [](int i, int j, int k) { return glm::ivec3(j, k, i); }));
}

// Voxel axes along L, A, S: the second axis flipped, so no rotation turns it into the first
// storage. The sform says so in NIfTI's RAS coordinates.
inline std::filesystem::path writeNifti(const ScratchDir& dir) {
    std::string header(352, '\0');
    const auto put = [&](std::size_t at, auto value) {
        std::memcpy(header.data() + at, &value, sizeof value);
    };
    put(0, std::int32_t{348});
    const std::int16_t dim[8] = {3, kLeft, kPosterior, kSuperior, 1, 1, 1, 1};
    std::memcpy(header.data() + 40, dim, sizeof dim);
    put(70, std::int16_t{2});  // DT_UNSIGNED_CHAR
    put(72, std::int16_t{8});  // bitpix
    const float pixdim[8] = {1.0f, 1.0f, 1.5f, 2.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    std::memcpy(header.data() + 76, pixdim, sizeof pixdim);
    put(108, 352.0f);           // vox_offset
    put(254, std::int16_t{1});  // sform_code: scanner
    // Voxel (0, 0, 0) is the scan's (0, kPosterior - 1, 0); RAS = (-x, -y, z) of LPS.
    const float rasX[4] = {-1.0f, 0.0f, 0.0f, 3.5f};
    const float rasY[4] = {0.0f, 1.5f, 0.0f, float(-(kOrigin.y + (kPosterior - 1) * kSpacing.y))};
    const float rasZ[4] = {0.0f, 0.0f, 2.0f, 10.0f};
    std::memcpy(header.data() + 280, rasX, sizeof rasX);
    std::memcpy(header.data() + 296, rasY, sizeof rasY);
    std::memcpy(header.data() + 312, rasZ, sizeof rasZ);
    std::memcpy(header.data() + 344, "n+1", 4);
    return dir.write("scan.nii",
                     header + voxelBytes({kLeft, kPosterior, kSuperior}, [](int i, int j, int k) {
                         return glm::ivec3(i, kPosterior - 1 - j, k);
                     }));
}

// One sagittal image per a: columns run Posterior, rows Inferior (the slice normal is the
// patient's Right). Stored as value + 1024 with intercept -1024, as CT is.
inline std::filesystem::path writeDicomSeries(const ScratchDir& dir) {
    const std::filesystem::path folder = dir.file("sagittal");
    std::filesystem::create_directory(folder);
    for (int a = 0; a < kLeft; ++a) {
        DicomImage image;
        image.instanceUid.append(".").append(std::to_string(a + 1));
        image.rowDirection = {0.0, 1.0, 0.0};
        image.columnDirection = {0.0, 0.0, -1.0};
        image.position = kOrigin + glm::dvec3(a * kSpacing.x, 0.0, (kSuperior - 1) * kSpacing.z);
        image.columnSpacing = kSpacing.y;
        image.rowSpacing = kSpacing.z;
        image.sliceThickness = kSpacing.x;
        image.intercept = -1024.0;
        image.columns = kPosterior;
        image.rows = kSuperior;
        for (int row = 0; row < kSuperior; ++row) {
            for (int column = 0; column < kPosterior; ++column) {
                image.pixels.push_back(
                    std::uint16_t(scanValue(a, column, kSuperior - 1 - row) + 1024));
            }
        }
        // Names in another order than the positions: the reader must sort by position.
        // append, not "a" + b: GCC 12 warns wrongly (-Wrestrict) of the operator+ that inserts.
        std::string name = "image";
        writeDicomFile(folder / name.append(std::to_string((a * 5 + 3) % kLeft)).append(".dcm"),
                       image);
    }
    return folder;
}

/// The four storages, in the order above.
inline std::vector<std::filesystem::path> writeAllStorages(const ScratchDir& dir) {
    return {writeNrrd(dir), writeMetaImage(dir), writeNifti(dir), writeDicomSeries(dir)};
}

}  // namespace voxscope::test::orientation
