#include "core/io/medical/size_guard.h"

#include <limits>

namespace voxscope::core::medical {

std::string formatGrid(std::span<const std::uint64_t> dims) {
    std::string text;
    for (const std::uint64_t dim : dims) {
        if (!text.empty()) {
            text += 'x';
        }
        text += std::to_string(dim);
    }
    return text;
}

std::uint64_t claimedBytes(std::span<const std::uint64_t> dims, int bytesPerVoxel,
                           const InputErrorSource& err) {
    std::uint64_t bytes = std::uint64_t(bytesPerVoxel);
    for (const std::uint64_t dim : dims) {
        if (dim == 0) {
            err.fail("header", "a voxel grid with no empty side", formatGrid(dims));
        }
        if (dim > std::uint64_t(std::numeric_limits<int>::max()) ||
            __builtin_mul_overflow(bytes, dim, &bytes)) {
            err.fail("header", "a voxel grid whose size fits in 64 bits",
                     formatGrid(dims) + ", which overflows");
        }
    }
    return bytes;
}

void checkClaimFits(std::uint64_t claimed, std::uint64_t availableBytes, bool compressed,
                    const InputErrorSource& err) {
    const std::uint64_t limit =
        compressed ? (availableBytes > std::numeric_limits<std::uint64_t>::max() / kMaxDeflateRatio
                          ? std::numeric_limits<std::uint64_t>::max()
                          : availableBytes * kMaxDeflateRatio)
                   : availableBytes;
    if (claimed > limit) {
        const std::string held =
            compressed ? std::to_string(availableBytes) + " compressed bytes (at most " +
                             std::to_string(limit) + " once expanded)"
                       : std::to_string(availableBytes) + " bytes of voxel data";
        err.fail("header", std::to_string(claimed) + " bytes of voxels that the file can hold",
                 held);
    }
}

}  // namespace voxscope::core::medical
