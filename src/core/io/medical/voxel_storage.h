#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "core/volume/volume.h"

namespace voxscope::core::medical {

/// A voxel type as a medical file stores it (ITK's component types, NIfTI's and DICOM's).
enum class FileVoxelType {
    UInt8,
    Int8,
    UInt16,
    Int16,
    UInt32,
    Int32,
    UInt64,
    Int64,
    Float32,
    Float64
};

/// "uint8", "int16", "float32"...: the `type` key of `info`.
std::string_view fileVoxelTypeName(FileVoxelType type);
int fileVoxelBytes(FileVoxelType type);

/// A volume in 8 or 16 bits and what its storage costs in accuracy.
struct StoredVoxels {
    Volume volume;
    std::string precision;  // empty when every file value maps exactly; else the rounding step
};

/// Turns voxels of the file's type (native byte order, x fastest, dims.x * dims.y * dims.z of
/// them) into 8- or 16-bit storage with data units value = offset + scale * stored, where
/// fileUnits is the file's own rescale (DICOM slope/intercept, NIfTI scl_slope/scl_inter).
/// 8-bit types stay 8 bits; 16-bit types, and wider integers or integral floats spanning at most
/// 65535, are exact in 16 bits (signed ones shifted by their minimum); anything else is rounded
/// onto 65536 levels between its minimum and maximum, and precision says by how much. NaN is
/// no data: the value span leaves it out, it is stored as 0 and the volume's noData() says so,
/// the values taking the levels from 1 up (65535 of them where they are rounded). Infinities
/// count as the finite minimum or maximum.
StoredVoxels storeVoxels(std::span<const std::byte> fileVoxels, FileVoxelType type, glm::ivec3 dims,
                         glm::vec3 spacing, DataUnits fileUnits);

/// Whether storeInPlace takes the type: 8- and 16-bit integers, whose storage is their size.
bool storesInPlace(FileVoxelType type);
/// The storage storeInPlace wants for such a type: UInt8 for 8 bits, UInt16 for 16.
VoxelType inPlaceStorage(FileVoxelType type);

/// storeVoxels without the copy, for a reader that decodes the file's voxels of a type
/// storesInPlace takes (native byte order, bit for bit) straight into a volume of
/// inPlaceStorage(type): the same stored values, data units and value range storeVoxels gives.
StoredVoxels storeInPlace(Volume volume, FileVoxelType type, DataUnits fileUnits);

}  // namespace voxscope::core::medical
