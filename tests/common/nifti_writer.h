#pragma once

// A NIfTI-1 single-file header written by hand (the NIfTI-1 standard's field offsets): 348
// bytes, 4 of extension flag, voxels from byte 352. Callers add the fields they test (qform,
// sform, scaling) at their offsets.
#include <array>
#include <cstdint>
#include <cstring>
#include <string>

namespace voxscope::test {

inline constexpr std::int16_t kNiftiInt16 = 4;
inline constexpr std::int16_t kNiftiFloat32 = 16;

inline void putNiftiField(std::string& header, std::size_t at, const auto& value) {
    std::memcpy(header.data() + at, &value, sizeof value);
}

/// dims: nx, ny, nz; pixdim[0] is qfac, pixdim[1..3] the spacing.
inline std::string niftiHeader(std::array<std::int16_t, 3> dims, std::int16_t datatype,
                               std::int16_t bitpix, const std::array<float, 8>& pixdim) {
    std::string header(352, '\0');
    putNiftiField(header, 0, std::int32_t{348});
    const std::array<std::int16_t, 8> dim{3, dims[0], dims[1], dims[2], 1, 1, 1, 1};
    putNiftiField(header, 40, dim);
    putNiftiField(header, 70, datatype);
    putNiftiField(header, 72, bitpix);
    putNiftiField(header, 76, pixdim);
    putNiftiField(header, 108, 352.0f);  // vox_offset
    std::memcpy(header.data() + 344, "n+1", 4);
    return header;
}

}  // namespace voxscope::test
