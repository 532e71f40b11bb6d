// GPU-free: the numbers the shaders and C++ must agree on come from the one shared file, and the
// shader text the renderer compiles holds that very file (and the one jitter hash), so the CPU
// reference and the GPU read the same constants.
#include "core/base/shader_constants.h"
#include "core/scene/render_settings.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>

#include "core/base/atomic_file.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/brick_grid.h"
#include "core/volume/value_domain.h"
#include "render/shader_library.h"

namespace voxscope {
namespace {

static_assert(core::kTransferEntryCount == core::shader::kTransferEntryCount);
static_assert(std::tuple_size_v<core::TransferFunction::Entries> ==
              std::size_t(core::shader::kTransferEntryCount));
static_assert(core::BrickGrid::kBrickSize == core::shader::kBrickSize);
static_assert(core::shader::kModeDvr == int(core::RenderMode::DirectVolumeRendering));
static_assert(core::shader::kModeMip == int(core::RenderMode::MaximumIntensityProjection));
static_assert(core::shader::kModeMinip == int(core::RenderMode::MinimumIntensityProjection));
static_assert(core::shader::kModeAverage == int(core::RenderMode::AverageIntensityProjection));
static_assert(core::shader::kModeIso == int(core::RenderMode::Isosurface));
static_assert(core::shader::kCompositingFrontToBack != core::shader::kCompositingBackToFront);

TEST(ShaderConstants, FloatFormsMatchTheCounts) {
    EXPECT_EQ(core::shader::kTransferEntries, float(core::kTransferEntryCount));
    EXPECT_EQ(core::shader::kLastTransferEntry, float(core::kTransferEntryCount - 1));
    EXPECT_EQ(core::shader::kBrickVoxels, float(core::BrickGrid::kBrickSize));
}

TEST(ShaderConstants, EachSamplerHasItsOwnTextureUnit) {
    const int units[] = {core::shader::kVolumeTextureUnit,     core::shader::kTransferTextureUnit,
                         core::shader::kSceneDepthUnit,        core::shader::kOccupancyTextureUnit,
                         core::shader::kBrickRangeTextureUnit, core::shader::kGradientTextureUnit};
    for (std::size_t i = 0; i < std::size(units); ++i) {
        EXPECT_GE(units[i], 0);
        EXPECT_LT(units[i], 16);  // GL_MAX_TEXTURE_IMAGE_UNITS is at least 16
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_NE(units[i], units[j]) << "samplers " << i << " and " << j;
        }
    }
}

std::string sharedFile(const char* name) {
    return core::readWholeFile(std::filesystem::path(VOXSCOPE_SOURCE_DIR) / "shaders" / name,
                               1 << 20);
}

std::size_t occurrences(const std::string& text, const std::string& part) {
    std::size_t count = 0;
    for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
        ++count;
    }
    return count;
}

// The embedded shaders are built from the files C++ compiled with, and both pipelines include
// them: a stale embedding or a shader with a copy of its own would fail here.
TEST(ShaderConstants, BothPipelinesCompileTheSharedFiles) {
    const std::string constants = sharedFile("ray_march_constants.glsl");
    const std::string jitter = sharedFile("jitter_fraction.glsl");
    for (const char* stage : {"volume.frag", "volume.comp"}) {
        const std::string source = render::shaderSource(stage);
        EXPECT_EQ(occurrences(source, constants), 1u) << stage;
        EXPECT_EQ(occurrences(source, jitter), 1u) << stage;
        EXPECT_EQ(occurrences(source, "float jitterFraction("), 1u) << stage;
        EXPECT_EQ(occurrences(source, "const float kTransferEntries"), 1u) << stage;
    }
}

}  // namespace
}  // namespace voxscope
