#pragma once

// Decoding one DICOM image's pixel cells into the file's voxel type, through GDCM: the second
// file that includes GDCM (dicom_series_reader.cpp reads the headers), whose header names its
// types without including them.
#include <cstdint>
#include <span>
#include <string>

#include "core/io/medical/pixel_cells.h"
#include "core/io/medical/voxel_storage.h"

namespace gdcm {
class Image;
}

namespace voxscope::core::medical {

struct DicomCells {
    FileVoxelType type = FileVoxelType::UInt16;  // what a cell becomes: one-bit cells UInt8
    CellBits bits;
    bool bigEndian = false;  // native pixel data in Explicit VR Big Endian
};

/// The cells of an image GDCM has read; refuses colour and Bits Allocated other than 1, 8, 16
/// and 32 (naming file).
DicomCells cellsOf(const gdcm::Image& image, const std::string& file);

/// The bytes count cells take in the file's native pixel data (one-bit cells packed).
std::uint64_t cellBytes(const DicomCells& cells, std::uint64_t count);

/// Decodes the image into destination, destination.size() / fileVoxelBytes(cells.type) values
/// of cells.type: the stored bits of each cell, sign-extended; one-bit cells as 0 and 1; whole
/// 32-bit big-endian values. False when GDCM cannot decode it or it holds fewer cells.
bool decodeCells(const gdcm::Image& image, const DicomCells& cells,
                 std::span<std::byte> destination);

}  // namespace voxscope::core::medical
