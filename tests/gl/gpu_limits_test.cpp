// The GPU limits of a real context (render/gpu_limits.h).
#include "render/gpu_limits.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "render/headless_context.h"

namespace voxscope::render {
namespace {

TEST(GpuLimits, TheContextReportsItsTextureLimitAndMemoryWhereItCan) {
    const HeadlessContext context;
    const GpuLimits limits = queryGpuLimits();
    GLint driverMax = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &driverMax);
    EXPECT_GE(driverMax, 256);  // OpenGL 3.3's minimum
    EXPECT_LE(limits.max3DTextureSize, driverMax);
    const bool driverTells = epoxy_has_gl_extension("GL_NVX_gpu_memory_info") ||
                             epoxy_has_gl_extension("GL_ATI_meminfo");
    if (driverTells) {
        EXPECT_TRUE(limits.freeMemoryBytes);
        EXPECT_GT(*limits.freeMemoryBytes, 0u);
    }
    std::printf("%s: GL_MAX_3D_TEXTURE_SIZE %d (used: %d), free memory %s\n",
                context.renderer().c_str(), driverMax, limits.max3DTextureSize,
                limits.freeMemoryBytes ? (std::to_string(*limits.freeMemoryBytes >> 20) +
                                          " MiB from " + limits.memorySource)
                                             .c_str()
                                       : "unknown (the driver cannot tell)");
}

}  // namespace
}  // namespace voxscope::render
