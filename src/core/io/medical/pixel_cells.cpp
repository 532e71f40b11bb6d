#include "core/io/medical/pixel_cells.h"

#include <cstring>
#include <type_traits>
#include <utility>

#include "core/base/check.h"

namespace voxscope::core::medical {

namespace {

template <class T>
void keepStoredBitsAs(std::span<std::byte> bytes, int shift, int stored, bool isSigned) {
    using Unsigned = std::make_unsigned_t<T>;
    // In 64 bits, so that no promotion to int brings a sign into the masks.
    const auto mask = Unsigned((std::uint64_t{1} << stored) - 1);
    const auto sign = Unsigned(std::uint64_t{1} << (stored - 1));
    for (std::size_t at = 0; at + sizeof(T) <= bytes.size(); at += sizeof(T)) {
        Unsigned cell;
        std::memcpy(&cell, bytes.data() + at, sizeof(T));
        cell = Unsigned((cell >> shift) & mask);
        if (isSigned && (cell & sign) != 0) {
            cell = Unsigned(cell | Unsigned(~std::uint64_t{mask}));  // the sign fills the rest
        }
        std::memcpy(bytes.data() + at, &cell, sizeof(T));
    }
}

}  // namespace

void keepStoredBits(std::span<std::byte> cells, CellBits bits) {
    VOXSCOPE_CHECK(bits.allocated == 8 || bits.allocated == 16 || bits.allocated == 32);
    const int stored =
        bits.stored >= 1 && bits.stored <= bits.allocated ? bits.stored : bits.allocated;
    const bool validHigh = bits.highBit >= stored - 1 && bits.highBit < bits.allocated;
    const int shift = (validHigh ? bits.highBit : stored - 1) - (stored - 1);
    if (stored == bits.allocated) {
        return;  // the whole cell is the value
    }
    switch (bits.allocated) {
        case 8:
            keepStoredBitsAs<std::uint8_t>(cells, shift, stored, bits.isSigned);
            break;
        case 16:
            keepStoredBitsAs<std::uint16_t>(cells, shift, stored, bits.isSigned);
            break;
        default:
            keepStoredBitsAs<std::uint32_t>(cells, shift, stored, bits.isSigned);
            break;
    }
}

void unpackBits(std::span<const std::byte> packed, std::span<std::uint8_t> out) {
    VOXSCOPE_CHECK(packed.size() >= (out.size() + 7) / 8);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = std::uint8_t((std::to_integer<unsigned>(packed[i / 8]) >> (i % 8)) & 1u);
    }
}

void exchangeHalfWords(std::span<std::byte> cells32) {
    for (std::size_t at = 0; at + 4 <= cells32.size(); at += 4) {
        std::swap(cells32[at], cells32[at + 2]);
        std::swap(cells32[at + 1], cells32[at + 3]);
    }
}

}  // namespace voxscope::core::medical
