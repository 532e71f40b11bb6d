#pragma once

// What a NRRD or MetaImage header says about where its voxels are, read from the header text
// without ITK, so the claimed grid can be checked against the data before ITK allocates.
#include <cstdint>
#include <filesystem>

#include "core/base/input_error.h"

namespace voxscope::core::medical {

struct VoxelData {
    std::uint64_t availableBytes = 0;  // bytes of the file (or part of it) that hold the voxels
    bool compressed = false;           // gzip, zlib or bzip2: availableBytes is the stream
    bool gzip = false;                 // a zlib or gzip stream, which checkDeflateStream reads
    std::filesystem::path file;        // the file holding them (the header's own, or beside it)
    std::uint64_t offset = 0;          // where they start in it
};

/// From a .nrrd (data after the blank line) or .nhdr ("data file:" beside it) header.
VoxelData nrrdVoxelData(const std::filesystem::path& path, const InputErrorSource& err);
/// From a .mha (ElementDataFile = LOCAL) or .mhd (ElementDataFile names the file) header.
VoxelData metaImageVoxelData(const std::filesystem::path& path, const InputErrorSource& err);

}  // namespace voxscope::core::medical
