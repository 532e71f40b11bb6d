#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/volume/downsample.h"

namespace voxscope::render {

/// What the GPU can hold of a volume, as the driver reports it.
///
/// Two environment variables lower the limits, to try the too-large path on any machine (the
/// tests do): VOXSCOPE_MAX_3D_TEXTURE_SIZE=N takes the smaller of N and the driver's
/// GL_MAX_3D_TEXTURE_SIZE; VOXSCOPE_GPU_MEMORY_MB=M takes M MiB as the free memory (the smaller
/// of M and the driver's figure where the driver tells). Anything but a positive integer is
/// ignored with a line on stderr.
struct GpuLimits {
    /// GL_MAX_3D_TEXTURE_SIZE, after VOXSCOPE_MAX_3D_TEXTURE_SIZE.
    int max3DTextureSize = 0;
    /// Free GPU memory in bytes; nullopt where the driver cannot tell (Mesa, including
    /// llvmpipe, offers neither extension).
    std::optional<std::uint64_t> freeMemoryBytes;
    /// Where freeMemoryBytes came from: "GL_NVX_gpu_memory_info", "GL_ATI_meminfo",
    /// "VOXSCOPE_GPU_MEMORY_MB", or empty when unknown.
    std::string memorySource;

    /// The budget one volume texture gets: every side at most max3DTextureSize, and where the
    /// free memory is known, at most kVolumeMemoryShare of it (the rest is for the brick
    /// textures, the viewports' frame buffers and whatever else the driver needs).
    core::TextureBudget volumeBudget() const;
};

constexpr double kVolumeMemoryShare = 0.9;

/// Asks the current context: GL_MAX_3D_TEXTURE_SIZE, and the free memory from
/// GL_NVX_gpu_memory_info (GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM) or GL_ATI_meminfo
/// (TEXTURE_FREE_MEMORY, the largest free block's total), then applies the environment
/// overrides. Needs a current context.
GpuLimits queryGpuLimits();

/// GL_RENDERER of the current context ("llvmpipe (LLVM 15.0.6, 256 bits)"; empty if it gives
/// none). Needs a current context.
std::string currentRendererName();

/// The environment overrides on what the driver said; the variables' values are passed in (null
/// when unset) so this is testable without a context or an environment.
GpuLimits applyLimitOverrides(GpuLimits driver, const char* maxTextureSize,
                              const char* memoryMegabytes);

}  // namespace voxscope::render
