// The environment overrides of the GPU limits, without a context (render/gpu_limits.h).
#include "render/gpu_limits.h"

#include <gtest/gtest.h>

namespace voxscope::render {
namespace {

GpuLimits llvmpipe() { return {2048, std::nullopt, ""}; }
GpuLimits nvidia() { return {16384, std::uint64_t{8} << 30, "GL_NVX_gpu_memory_info"}; }

TEST(GpuLimits, WithoutOverridesTheDriverSays) {
    const GpuLimits limits = applyLimitOverrides(nvidia(), nullptr, nullptr);
    EXPECT_EQ(limits.max3DTextureSize, 16384);
    EXPECT_EQ(limits.freeMemoryBytes, std::uint64_t{8} << 30);
    EXPECT_EQ(limits.memorySource, "GL_NVX_gpu_memory_info");
}

TEST(GpuLimits, TheTextureSizeOverrideOnlyLowersTheLimit) {
    EXPECT_EQ(applyLimitOverrides(llvmpipe(), "100", nullptr).max3DTextureSize, 100);
    // The driver's limit is real: a larger value cannot raise it.
    EXPECT_EQ(applyLimitOverrides(llvmpipe(), "4096", nullptr).max3DTextureSize, 2048);
}

TEST(GpuLimits, TheMemoryOverrideStandsInForAnUnknownFigureOrLowersAKnownOne) {
    const GpuLimits unknown = applyLimitOverrides(llvmpipe(), nullptr, "64");
    EXPECT_EQ(unknown.freeMemoryBytes, std::uint64_t{64} << 20);
    EXPECT_EQ(unknown.memorySource, "VOXSCOPE_GPU_MEMORY_MB");
    EXPECT_EQ(applyLimitOverrides(nvidia(), nullptr, "64").freeMemoryBytes,
              std::uint64_t{64} << 20);
    const GpuLimits higher = applyLimitOverrides(nvidia(), nullptr, "100000");
    EXPECT_EQ(higher.freeMemoryBytes, std::uint64_t{8} << 30);
    EXPECT_EQ(higher.memorySource, "GL_NVX_gpu_memory_info");
    // Huge values saturate instead of wrapping around.
    EXPECT_GT(*applyLimitOverrides(llvmpipe(), nullptr, "9223372036854775807").freeMemoryBytes,
              std::uint64_t{1} << 50);
}

TEST(GpuLimits, AnythingButAPositiveIntegerIsIgnored) {
    for (const char* bad : {"", "0", "-5", "12abc", "1e3", " 7", "lots"}) {
        const GpuLimits limits = applyLimitOverrides(llvmpipe(), bad, bad);
        EXPECT_EQ(limits.max3DTextureSize, 2048) << bad;
        EXPECT_FALSE(limits.freeMemoryBytes) << bad;
    }
}

TEST(GpuLimits, TheVolumeGetsTheSidesAndNineTenthsOfTheFreeMemory) {
    const core::TextureBudget known = nvidia().volumeBudget();
    EXPECT_EQ(known.maxSide, 16384);
    EXPECT_EQ(known.maxBytes, std::uint64_t(double(std::uint64_t{8} << 30) * 0.9));
    const core::TextureBudget unknown = llvmpipe().volumeBudget();
    EXPECT_EQ(unknown.maxSide, 2048);
    EXPECT_FALSE(unknown.maxBytes);
}

}  // namespace
}  // namespace voxscope::render
