#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/base/input_error.h"

namespace voxscope::core::medical {

/// Deflate (gzip, zlib) writes at least one bit per 258-byte match plus its block overhead, so a
/// stream expands at most about 1032-fold: the most a compressed file of N bytes can hold.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

/// The bytes a header's voxel grid needs (the product of dims and bytesPerVoxel), refusing a
/// zero or a product that overflows 64 bits, and grid sides that do not fit an int.
std::uint64_t claimedBytes(std::span<const std::uint64_t> dims, int bytesPerVoxel,
                           const InputErrorSource& err);

/// Refuses, before anything is allocated, a claim that the data cannot hold: more than
/// availableBytes when stored plain, more than kMaxDeflateRatio times it when compressed.
void checkClaimFits(std::uint64_t claimed, std::uint64_t availableBytes, bool compressed,
                    const InputErrorSource& err);

/// "128x96x114" for a message.
std::string formatGrid(std::span<const std::uint64_t> dims);

}  // namespace voxscope::core::medical
