#include "render/gpu_limits.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace voxscope::render {

namespace {

// Both extensions report kilobytes (KiB).
constexpr std::uint64_t kKiB = 1024;
constexpr std::uint64_t kMiB = 1024 * 1024;

std::optional<std::int64_t> positiveInteger(const char* name, const char* text) {
    if (!text || !*text) {
        return std::nullopt;
    }
    std::int64_t value = 0;
    const char* end = text + std::strlen(text);
    const auto [rest, error] = std::from_chars(text, end, value);
    if (error != std::errc() || rest != end || value <= 0) {
        std::fprintf(stderr, "voxscope: %s: expected a positive integer, found \"%s\" (ignored)\n",
                     name, text);
        return std::nullopt;
    }
    return value;
}

std::optional<std::uint64_t> driverFreeMemory(std::string* source) {
    if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) {
        GLint kilobytes = 0;
        glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &kilobytes);
        *source = "GL_NVX_gpu_memory_info";
        return std::uint64_t(std::max(kilobytes, 0)) * kKiB;
    }
    if (epoxy_has_gl_extension("GL_ATI_meminfo")) {
        // Total free, largest free block, total auxiliary free, largest auxiliary free block.
        GLint kilobytes[4] = {};
        glGetIntegerv(GL_TEXTURE_FREE_MEMORY_ATI, kilobytes);
        *source = "GL_ATI_meminfo";
        return std::uint64_t(std::max(kilobytes[0], 0)) * kKiB;
    }
    return std::nullopt;
}

}  // namespace

core::TextureBudget GpuLimits::volumeBudget() const {
    core::TextureBudget budget;
    budget.maxSide = max3DTextureSize;
    if (freeMemoryBytes) {
        budget.maxBytes = std::uint64_t(double(*freeMemoryBytes) * kVolumeMemoryShare);
    }
    return budget;
}

GpuLimits queryGpuLimits() {
    GpuLimits limits;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limits.max3DTextureSize);
    limits.freeMemoryBytes = driverFreeMemory(&limits.memorySource);
    return applyLimitOverrides(limits, std::getenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE"),
                               std::getenv("VOXSCOPE_GPU_MEMORY_MB"));
}

GpuLimits applyLimitOverrides(GpuLimits driver, const char* maxTextureSize,
                              const char* memoryMegabytes) {
    if (const auto side = positiveInteger("VOXSCOPE_MAX_3D_TEXTURE_SIZE", maxTextureSize)) {
        driver.max3DTextureSize = int(std::min<std::int64_t>(driver.max3DTextureSize, *side));
    }
    if (const auto megabytes = positiveInteger("VOXSCOPE_GPU_MEMORY_MB", memoryMegabytes)) {
        // At most 2^40 MiB, so the product stays within 64 bits.
        const std::uint64_t bytes =
            std::uint64_t(std::min<std::int64_t>(*megabytes, 1ll << 40)) * kMiB;
        if (!driver.freeMemoryBytes || bytes < *driver.freeMemoryBytes) {
            driver.freeMemoryBytes = bytes;
            driver.memorySource = "VOXSCOPE_GPU_MEMORY_MB";
        }
    }
    return driver;
}

std::string currentRendererName() {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name ? std::string(name) : std::string();
}

}  // namespace voxscope::render
