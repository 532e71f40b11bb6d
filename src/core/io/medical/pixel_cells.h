#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace voxscope::core::medical {

/// How a DICOM pixel cell holds its value (PS3.3 C.7.6.3.1, PS3.5 8.1.1): BitsStored bits of
/// the BitsAllocated, the highest of them at HighBit; the other bits (overlays in old files,
/// whatever a codec left) are no part of the value.
struct CellBits {
    int allocated = 16;  // 1, 8, 16 or 32
    int stored = 16;
    int highBit = 15;
    bool isSigned = false;  // PixelRepresentation 1: two's complement within the stored bits
};

/// Rewrites cells (native byte order, 8, 16 or 32 bits each) as the values they store: the
/// stored bits taken from HighBit down, sign-extended from HighBit when signed. A cell already
/// so (a decoder that extended it) is left as it is. A HighBit outside BitsStored-1 ..
/// BitsAllocated-1 is taken as BitsStored-1, the only layout the standard now allows.
void keepStoredBits(std::span<std::byte> cells, CellBits bits);

/// One-bit cells (BitsAllocated 1: a segmentation, an overlay), packed eight a byte with the
/// first pixel in the lowest bit and no padding at row ends (PS3.5 8.1.1), as one byte each, 0
/// or 1. packed holds at least (out.size() + 7) / 8 bytes.
void unpackBits(std::span<const std::byte> packed, std::span<std::uint8_t> out);

/// For 32-bit cells that a reader byte-swapped as 16-bit words (the OW rule of PS3.5 6.2) where
/// the file held whole 32-bit big-endian values: exchanges the two halves of every cell.
void exchangeHalfWords(std::span<std::byte> cells32);

}  // namespace voxscope::core::medical
