#include "core/io/medical/dicom_pixel_decoding.h"

#include <gdcmImage.h>

#include <vector>

#include "core/base/input_error.h"

namespace voxscope::core::medical {

namespace {

FileVoxelType voxelTypeOf(const gdcm::PixelFormat& format, const InputErrorSource& err) {
    if (format.GetSamplesPerPixel() != 1) {
        err.fail("pixel data", "one sample a pixel (greyscale)",
                 std::to_string(format.GetSamplesPerPixel()) + " (colour)");
    }
    const bool isSigned = format.GetPixelRepresentation() == 1;
    switch (format.GetBitsAllocated()) {
        case 1:
            return FileVoxelType::UInt8;
        case 8:
            return isSigned ? FileVoxelType::Int8 : FileVoxelType::UInt8;
        case 16:
            return isSigned ? FileVoxelType::Int16 : FileVoxelType::UInt16;
        case 32:
            return format.GetScalarType() == gdcm::PixelFormat::FLOAT32
                       ? FileVoxelType::Float32
                       : (isSigned ? FileVoxelType::Int32 : FileVoxelType::UInt32);
        default:
            break;
    }
    err.fail("pixel data", "1, 8, 16 or 32 bits allocated a pixel",
             std::to_string(format.GetBitsAllocated()));
}

}  // namespace

DicomCells cellsOf(const gdcm::Image& image, const std::string& file) {
    const gdcm::PixelFormat& format = image.GetPixelFormat();
    DicomCells cells;
    cells.type = voxelTypeOf(format, InputErrorSource(file));
    cells.bits = {format.GetBitsAllocated(), format.GetBitsStored(), format.GetHighBit(),
                  format.GetPixelRepresentation() == 1};
    cells.bigEndian = image.GetTransferSyntax() == gdcm::TransferSyntax::ExplicitVRBigEndian;
    return cells;
}

std::uint64_t cellBytes(const DicomCells& cells, std::uint64_t count) {
    return cells.bits.allocated == 1 ? (count + 7) / 8 : count * fileVoxelBytes(cells.type);
}

bool decodeCells(const gdcm::Image& image, const DicomCells& cells,
                 std::span<std::byte> destination) {
    if (cells.bits.allocated == 1) {
        // GDCM hands one-bit data over packed, as the file has it.
        std::vector<std::byte> packed(image.GetBufferLength());
        if (packed.size() < cellBytes(cells, destination.size()) ||
            !image.GetBuffer(reinterpret_cast<char*>(packed.data()))) {
            return false;
        }
        unpackBits(packed,
                   {reinterpret_cast<std::uint8_t*>(destination.data()), destination.size()});
        return true;
    }
    if (image.GetBufferLength() != destination.size() ||
        !image.GetBuffer(reinterpret_cast<char*>(destination.data()))) {
        return false;
    }
    if (cells.bigEndian && cells.bits.allocated == 32) {
        // GDCM (and DCMTK 3.6.7 alike) swap OW pixel data as 16-bit words, while the 32-bit
        // big-endian files in use (RT Dose) hold whole big-endian values.
        exchangeHalfWords(destination);
    }
    if (cells.type != FileVoxelType::Float32) {
        keepStoredBits(destination, cells.bits);
    }
    return true;
}

}  // namespace voxscope::core::medical
