// Gradient opacity on the GPU: the ramp cases the CPU reference is checked on by hand
// (tests/unit/gradient_opacity_test.cpp), then the GPU against the reference on a phantom and
// a real CT, within the 40 dB the other GPU-against-reference tests hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/io/raw_loader.h"
#include "core/transfer/gradient_opacity.h"
#include "core/volume/phantom.h"
#include "gradient_ramp.h"
#include "image_compare.h"
#include "render/headless_volume_renderer.h"
#include "render/volume_renderer.h"
#include "test_volumes.h"

namespace voxscope::render {
namespace {

using core::GradientOpacity;
using core::Image;
using core::RenderSettings;
using core::TransferFunction;
using core::Volume;
using namespace voxscope::test;

// One 8-bit step: the GPU's output is RGBA8.
constexpr float kOneStep = 1.0f / 255.0f;

using voxscope::test::gradientRampVolume;
using voxscope::test::gradientStepAt;
using voxscope::test::kRampSlopePerMm;

const glm::vec4 kColour{0.8f, 0.5f, 0.25f, 0.2f};

Image renderGpu(const Volume& volume, const TransferFunction& function,
                const core::OrbitCamera& camera, const RenderSettings& settings, int size) {
    HeadlessVolumeRenderer gpu(size, size);
    gpu.upload(volume, function);
    gpu.draw(camera, settings);
    return gpu.read();
}

Image renderReference(const Volume& volume, const TransferFunction& function,
                      const core::OrbitCamera& camera, const RenderSettings& settings, int size) {
    return core::renderCpu({volume, function, core::defaultValueDomain(volume)}, camera, settings,
                           size, size);
}

RenderSettings gated(RenderSettings settings, const GradientOpacity& function) {
    settings.gradientOpacity = function;
    return settings;
}

TEST(GpuGradientOpacity, AStepBelowTheSlopeChangesNothing) {
    const TransferFunction function = constantFunction(kColour);
    for (const core::Gradients source : {core::Gradients::OnTheFly, core::Gradients::Precomputed}) {
        RenderSettings settings;
        settings.gradients = source;
        const Image ungated = renderGpu(gradientRampVolume(), function, headOn(), settings, 9);
        const Image stepped = renderGpu(gradientRampVolume(), function, headOn(),
                                        gated(settings, gradientStepAt(kRampSlopePerMm / 8)), 9);
        EXPECT_EQ(maxByteDifference(stepped, ungated), 0);
        EXPECT_GT(ungated.at(4, 4).a, 0.5f);
    }
}

TEST(GpuGradientOpacity, AStepAboveTheSlopeMakesTheRampTransparent) {
    const TransferFunction function = constantFunction(kColour);
    for (const core::Gradients source : {core::Gradients::OnTheFly, core::Gradients::Precomputed}) {
        RenderSettings settings;
        settings.gradients = source;
        const Image image = renderGpu(gradientRampVolume(), function, headOn(),
                                      gated(settings, gradientStepAt(2 * kRampSlopePerMm)), 9);
        for (const glm::vec4& pixel : image.pixels) {
            EXPECT_EQ(core::toByte(pixel.a), 0);
            EXPECT_EQ(core::toByte(pixel.r), 0);
        }
    }
}

TEST(GpuGradientOpacity, HalfAFactorGivesTheClosedFormOpacityHeadOn) {
    // 0 at 0 to 1 at 8 per mm: 0.5 at the slope; 8 voxels deep: 1 - (1 - 0.5 a)^8.
    RenderSettings settings =
        gated(unshaded(), GradientOpacity::fromPoints({{0.0, 0.0}, {8.0, 1.0}}));
    settings.gradients = core::Gradients::OnTheFly;
    const float expected = 1.0f - std::pow(1.0f - 0.5f * kColour.a, 8.0f);
    const glm::vec4 centre =
        renderGpu(gradientRampVolume(), constantFunction(kColour), headOn(), settings, 9).at(4, 4);
    EXPECT_NEAR(centre.a, expected, kOneStep);
    EXPECT_NEAR(centre.r, kColour.r * expected, kOneStep);
}

void expectGpuMatchesReference(const Volume& volume, const RenderSettings& settings,
                               const std::string& name) {
    const TransferFunction ramp;
    const core::OrbitCamera camera;
    const Image gpu = renderGpu(volume, ramp, camera, settings, 64);
    const Image cpu = renderReference(volume, ramp, camera, settings, 64);
    const double decibels = psnr(gpu, cpu);
    EXPECT_GE(decibels, 40.0) << name << "; images in " << writeComparison(name, gpu, cpu);
    // The function must matter here, or the comparison says nothing about it.
    RenderSettings plain = settings;
    plain.gradientOpacity = GradientOpacity();
    const Image ungated = renderReference(volume, ramp, camera, plain, 64);
    EXPECT_LT(psnr(cpu, ungated), 30.0) << name;
    std::printf("%s: GPU against the reference %.1f dB, gated against ungated %.1f dB\n",
                name.c_str(), decibels, psnr(cpu, ungated));
}

TEST(GpuGradientOpacity, MatchesTheCpuReferenceOnAPhantom) {
    // The skull's edges are some 400 units per mm: a ramp to 1 at 1000 per mm makes the skull
    // half transparent, so the brain inside shows.
    const Volume volume = core::makeSheppLogan(48, core::SheppLoganContrast::Modified);
    const GradientOpacity ramp = GradientOpacity::fromPoints({{0.0, 0.0}, {1000.0, 1.0}});
    for (const core::Compositing order :
         {core::Compositing::FrontToBack, core::Compositing::BackToFront}) {
        for (const bool shading : {true, false}) {
            RenderSettings settings = gated(RenderSettings(), ramp);
            settings.compositing = order;
            settings.shading = shading;
            expectGpuMatchesReference(
                volume, settings,
                std::string("gradient-opacity-phantom-") +
                    (order == core::Compositing::FrontToBack ? "ftb" : "btf") +
                    (shading ? "-shaded" : "-unshaded"));
        }
    }
}

TEST(GpuGradientOpacity, MatchesTheCpuReferenceOnARealCt) {
    const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / "cthead16.raw";
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "real data not found at " << path;
    }
    const Volume volume = core::loadRaw(path);
    // `whole`: the whole value domain per voxel. A ramp to 1 at half of it fades the insides
    // and the weaker edges.
    const float whole =
        core::dataGradientPerRendererGradient(volume, core::defaultValueDomain(volume));
    RenderSettings settings =
        gated(RenderSettings(), GradientOpacity::fromPoints({{0.0, 0.0}, {0.5 * whole, 1.0}}));
    for (const core::Gradients source : {core::Gradients::Precomputed, core::Gradients::OnTheFly}) {
        settings.gradients = source;
        expectGpuMatchesReference(volume, settings,
                                  source == core::Gradients::Precomputed
                                      ? "gradient-opacity-cthead16-precomputed"
                                      : "gradient-opacity-cthead16-on-the-fly");
    }
}

}  // namespace
}  // namespace voxscope::render
