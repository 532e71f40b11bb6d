// The ray-march program's typed setters against the uniforms GLSL declares: a uniform added to
// the shaders without a setter, or a setter whose name no variant has, fails here.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/base/shader_constants.h"
#include "render/headless_context.h"
#include "render/ray_march_program.h"
#include "render/volume_renderer.h"

namespace voxscope::render {
namespace {

using core::RenderMode;

// Every mode in both pipelines with every switch off, and with every switch on that the mode
// can take (VolumeRenderer shades only DVR and the isosurface, applies gradient opacity only
// in DVR), once with precomputed gradients and once with gradients on the fly.
std::vector<RayMarchVariant> variants(bool withCompute) {
    std::vector<RayMarchVariant> all;
    for (int mode = 0; mode <= int(RenderMode::Isosurface); ++mode) {
        for (const bool compute : {false, true}) {
            if (compute && !withCompute) {
                continue;
            }
            const RayMarchVariant off{.mode = RenderMode(mode), .compute = compute};
            RayMarchVariant on = off;
            const bool dvr = on.mode == RenderMode::DirectVolumeRendering;
            on.compositing = core::Compositing::BackToFront;
            on.shading = dvr || on.mode == RenderMode::Isosurface;
            on.skipping = true;
            on.gradientOpacity = dvr;
            RayMarchVariant precomputed = on;
            precomputed.precomputedGradients = on.shading || on.gradientOpacity;
            all.insert(all.end(), {off, on, precomputed});
        }
    }
    return all;
}

class RayMarchProgramTest : public testing::Test {
protected:
    HeadlessContext m_context;
    bool m_compute = VolumeRenderer::computeAvailable();
};

TEST_F(RayMarchProgramTest, EveryActiveUniformOfEveryVariantHasASetter) {
    for (const RayMarchVariant& variant : variants(m_compute)) {
        const RayMarchProgram program(variant);
        const std::set<std::string> setters(program.uniformNames().begin(),
                                            program.uniformNames().end());
        const std::vector<std::string> active = activeUniformNames(program.id());
        // At least the rays, the steps and the volume are there in every variant.
        const std::set<std::string> activeSet(active.begin(), active.end());
        for (const char* always : {"viewport", "stepLocal", "volumeTexture"}) {
            EXPECT_TRUE(activeSet.contains(always)) << always << " in\n" << variant.defines();
        }
        for (const std::string& name : active) {
            EXPECT_TRUE(setters.contains(name))
                << "uniform " << name << " has no setter in RayMarchProgram; variant:\n"
                << variant.defines();
        }
    }
}

TEST_F(RayMarchProgramTest, EverySetterNamesAUniformOfSomeVariant) {
    std::set<std::string> active;
    std::vector<std::string> setters;
    for (const RayMarchVariant& variant : variants(m_compute)) {
        const RayMarchProgram program(variant);
        const std::vector<std::string> names = activeUniformNames(program.id());
        active.insert(names.begin(), names.end());
        setters.assign(program.uniformNames().begin(), program.uniformNames().end());
    }
    ASSERT_FALSE(setters.empty());
    for (const std::string& name : setters) {
        // The compute target exists only where compute shaders do.
        if (name == "target" && !m_compute) {
            continue;
        }
        EXPECT_TRUE(active.contains(name)) << "setter " << name << " names no uniform";
    }
}

TEST_F(RayMarchProgramTest, EverySamplerIsOnItsUnitFromTheStart) {
    std::set<std::string> checked;
    for (const RayMarchVariant& variant : variants(m_compute)) {
        const RayMarchProgram program(variant);
        const auto expectUnit = [&](const char* name, const Uniform<int>& sampler, int unit) {
            if (sampler.location() == -1) {
                return;  // not in this variant
            }
            GLint value = -1;
            glGetUniformiv(program.id(), sampler.location(), &value);
            EXPECT_EQ(value, unit) << name << " in\n" << variant.defines();
            checked.insert(name);
        };
        expectUnit("volumeTexture", program.volumeTexture, core::shader::kVolumeTextureUnit);
        expectUnit("transferTexture", program.transferTexture, core::shader::kTransferTextureUnit);
        expectUnit("sceneDepth", program.sceneDepth, core::shader::kSceneDepthUnit);
        expectUnit("occupancyTexture", program.occupancyTexture,
                   core::shader::kOccupancyTextureUnit);
        expectUnit("brickRangeTexture", program.brickRangeTexture,
                   core::shader::kBrickRangeTextureUnit);
        expectUnit("gradientTexture", program.gradientTexture, core::shader::kGradientTextureUnit);
    }
    EXPECT_EQ(checked.size(), 6u);
}

TEST_F(RayMarchProgramTest, ASetterSetsItsUniformInTheProgram) {
    const RayMarchProgram program(
        {.shading = true, .skipping = true, .precomputedGradients = false});
    glUseProgram(program.id());
    program.gradientStepVoxels.set(0.375f);
    program.phong.set({0.1f, 0.7f, 0.2f, 10.0f});
    program.brickCount.set({3, 5, 7});
    glUseProgram(0);
    float step = 0.0f;
    float phong[4] = {};
    GLint bricks[3] = {};
    glGetUniformfv(program.id(), program.gradientStepVoxels.location(), &step);
    glGetUniformfv(program.id(), program.phong.location(), phong);
    glGetUniformiv(program.id(), program.brickCount.location(), bricks);
    EXPECT_EQ(step, 0.375f);
    EXPECT_EQ(phong[1], 0.7f);
    EXPECT_EQ(phong[3], 10.0f);
    EXPECT_EQ(bricks[2], 7);
}

}  // namespace
}  // namespace voxscope::render
