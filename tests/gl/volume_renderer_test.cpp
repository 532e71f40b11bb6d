// The GPU ray marcher on the cases the CPU reference is checked on analytically, then against
// the CPU reference itself. Small images (9 to 96 px) keep llvmpipe fast.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <vector>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/io/raw_loader.h"
#include "core/io/transfer_function_io.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "render/headless_volume_renderer.h"
#include "test_volumes.h"

namespace voxscope::render {
namespace {

using core::Image;
using core::RenderSettings;
using core::TransferFunction;
using core::Volume;
using namespace voxscope::test;

// One 8-bit step: the GPU's output is RGBA8, so a value can be off by rounding alone.
constexpr float kOneStep = 1.0f / 255.0f;

Image renderGpu(const Volume& volume, const TransferFunction& function,
                const core::OrbitCamera& camera, const RenderSettings& settings, int width,
                int height, std::optional<core::ValueDomain> domain = std::nullopt) {
    HeadlessVolumeRenderer gpu(width, height);
    gpu.upload(volume, function);
    if (domain) {
        gpu.setValueDomain(*domain);
    }
    gpu.draw(camera, settings);
    return gpu.read();
}

TEST(GpuRayMarcher, TransparentVolumeLeavesTheBackgroundExactly) {
    const Volume volume = constantVolume({8, 8, 8}, 100);
    RenderSettings settings;
    settings.background = {0.2f, 0.4f, 0.6f};
    const Image image = renderGpu(volume, constantFunction({1.0f, 1.0f, 1.0f, 0.0f}),
                                  core::OrbitCamera(), settings, 32, 32);
    for (const glm::vec4& pixel : image.pixels) {
        EXPECT_EQ(core::toByte(pixel.r), 51);
        EXPECT_EQ(core::toByte(pixel.g), 102);
        EXPECT_EQ(core::toByte(pixel.b), 153);
        EXPECT_EQ(core::toByte(pixel.a), 0);
    }
}

TEST(GpuRayMarcher, ConstantVolumeHeadOnGivesTheClosedFormOpacity) {
    // 16 x 16 x 8 voxels: each centre ray crosses Z = 8 voxels of opacity a.
    const Volume volume = constantVolume({16, 16, 8}, 50);
    const float a = 0.1f;
    const glm::vec3 colour{0.8f, 0.5f, 0.25f};
    const float expected = 1.0f - std::pow(1.0f - a, 8.0f);
    for (const float step : {0.5f, 1.0f, 0.25f}) {
        RenderSettings settings = unshaded();
        settings.stepVoxels = step;
        const Image image =
            renderGpu(volume, constantFunction({colour, a}), headOn(), settings, 9, 9);
        const glm::vec4 centre = image.at(4, 4);
        EXPECT_NEAR(centre.a, expected, kOneStep) << "step " << step;
        EXPECT_NEAR(centre.r, colour.r * expected, kOneStep);
        EXPECT_NEAR(centre.g, colour.g * expected, kOneStep);
        EXPECT_NEAR(centre.b, colour.b * expected, kOneStep);
    }
}

TEST(GpuRayMarcher, SingleNonZeroEntryIsReadExactly) {
    // The half-texel test: every other entry is opaque white, so a lookup off by half a texel
    // would blend in white and show at once.
    const int k = 77;
    TransferFunction function = constantFunction(glm::vec4(1.0f));
    function.setEntry(k, {0.2f, 0.6f, 0.9f, 1.0f});
    const Image image =
        renderGpu(constantVolume({8, 8, 8}, std::uint8_t(k)), function, headOn(), unshaded(), 9, 9);
    EXPECT_EQ(core::toByte(image.at(4, 4).r), core::toByte(0.2f));
    EXPECT_EQ(core::toByte(image.at(4, 4).g), core::toByte(0.6f));
    EXPECT_EQ(core::toByte(image.at(4, 4).b), core::toByte(0.9f));
    EXPECT_EQ(core::toByte(image.at(4, 4).a), 255);
}

TEST(GpuRayMarcher, SingleNonZeroEntryIsReadExactlyFor16BitData) {
    // Domain [1000, 3550]: entry i sits at 1000 + 10 i. The R16 texture returns value / 65535
    // as a float, so the entry position is 200 within about 1e-4, not exactly: the colours are
    // chosen away from the 8-bit rounding boundaries (0.3 would be 76.5).
    const int k = 200;
    TransferFunction function = constantFunction(glm::vec4(1.0f));
    function.setEntry(k, {0.9f, 0.1f, 0.25f, 1.0f});
    Volume volume({8, 8, 8}, glm::vec3(1.0f), core::VoxelType::UInt16);
    std::fill(volume.voxels16().begin(), volume.voxels16().end(), std::uint16_t(1000 + 10 * k));
    volume.updateValueRange();
    const Image image = renderGpu(volume, function, headOn(), unshaded(), 9, 9,
                                  core::ValueDomain{1000.0f, 3550.0f});
    EXPECT_EQ(core::toByte(image.at(4, 4).r), core::toByte(0.9f));
    EXPECT_EQ(core::toByte(image.at(4, 4).g), core::toByte(0.1f));
    EXPECT_EQ(core::toByte(image.at(4, 4).b), core::toByte(0.25f));
}

TEST(GpuRayMarcher, MipOfABrightBallShowsTheTransferFunctionOfItsMaximum) {
    RenderSettings settings;
    settings.mode = core::RenderMode::MaximumIntensityProjection;
    const Image image =
        renderGpu(ballVolume(200, 10), TransferFunction(), headOn(), settings, 15, 15);
    const float v = 200.0f / 255.0f;  // the ramp's entry 200, premultiplied by itself
    EXPECT_NEAR(image.at(6, 6).r, v * v, kOneStep);
    EXPECT_NEAR(image.at(6, 6).a, v, kOneStep);
    EXPECT_NEAR(image.at(3, 3).a, 10.0f / 255.0f, kOneStep);  // misses the ball
    EXPECT_EQ(core::toByte(image.at(0, 0).a), 0);             // misses the box
}

// The projections of the unit tests (tests/unit/projection_modes_test.cpp) on the GPU: a thin
// dark slab is each ray's minimum, two halves average to the middle value.
TEST(GpuRayMarcher, MinimumAndAverageProjectionsShowTheValuesWorkedOutByHand) {
    const TransferFunction function = distinctFunction();
    const auto expect = [&](const Volume& volume, core::RenderMode mode, float value) {
        RenderSettings settings;
        settings.mode = mode;
        const Image image = renderGpu(volume, function, headOn(), settings, 15, 15);
        const glm::vec4 rgba = function.classify(value, core::defaultValueDomain(volume));
        for (const int at : {4, 7, 10}) {
            EXPECT_NEAR(image.at(at, 7).r, rgba.r * rgba.a, kOneStep) << core::renderModeName(mode);
            EXPECT_NEAR(image.at(at, 7).b, rgba.b * rgba.a, kOneStep) << core::renderModeName(mode);
            EXPECT_NEAR(image.at(at, 7).a, rgba.a, kOneStep) << core::renderModeName(mode);
        }
        EXPECT_EQ(core::toByte(image.at(0, 0).a), 0);  // beside the box
    };
    expect(slabVolume(200, 40, 15, 17), core::RenderMode::MinimumIntensityProjection, 40.0f);
    expect(slabVolume(0, 200, 16, 32), core::RenderMode::AverageIntensityProjection, 100.0f);
}

TEST(GpuRayMarcher, AnisotropicSpacingGivesASquareSilhouetteHeadOn) {
    const Volume volume = constantVolume({64, 64, 32}, 255, {1.0f, 1.0f, 2.0f});
    const Image image =
        renderGpu(volume, constantFunction(glm::vec4(1.0f)), headOn(), unshaded(), 90, 90);
    const PixelBounds square = opaqueBounds(image);
    EXPECT_EQ(square.width(), 60);
    EXPECT_EQ(square.height(), 60);
    EXPECT_EQ(square.left, 15);
    EXPECT_EQ(square.top, 15);
}

TEST(GpuRayMarcher, CameraInsideTheVolumeSeesWhatLiesAhead) {
    // As on the CPU: 22 half-voxel steps from the near plane to the face at z = -0.5.
    const float a = 0.05f;
    const Image image =
        renderGpu(constantVolume({16, 16, 16}, 50), constantFunction({1.0f, 1.0f, 1.0f, a}),
                  insideCamera(), unshaded(), 9, 9);
    EXPECT_NEAR(image.at(4, 4).a, 1.0f - std::pow(1.0f - a, 11.0f), kOneStep);
    EXPECT_NEAR(image.at(0, 0).a, image.at(4, 4).a, 0.05f);  // every pixel sees the volume
}

TEST(GpuRayMarcher, FrontToBackAndBackToFrontAgree) {
    const Volume volume = core::makeMarschnerLobb(32);
    RenderSettings backToFront;
    backToFront.compositing = core::Compositing::BackToFront;
    const Image a =
        renderGpu(volume, TransferFunction(), core::OrbitCamera(), RenderSettings(), 48, 48);
    const Image b = renderGpu(volume, TransferFunction(), core::OrbitCamera(), backToFront, 48, 48);
    EXPECT_LE(maxByteDifference(a, b), 2);
}

TEST(GpuRayMarcher, OpacityCorrectionMakesTheStepChangeNoiseNotThePicture) {
    RenderSettings fine = unshaded(), coarse = unshaded();
    fine.stepVoxels = 0.25f;
    coarse.stepVoxels = 1.0f;
    const Volume volume = gaussianBlob();
    const Image a = renderGpu(volume, faintRamp(), core::OrbitCamera(), fine, 48, 48);
    const Image b = renderGpu(volume, faintRamp(), core::OrbitCamera(), coarse, 48, 48);
    EXPECT_LE(maxByteDifference(a, b), 2);
}

// GPU against the CPU reference on the real volumes. The metric is the PSNR of the RGB bytes;
// the bound is 40 dB (an RMS error of 2.5 steps of 255). They cannot be bit-equal: the GPU
// filters the 3D texture with its own fixed-point weights and rounds the result to 8 bits.
struct ReferenceCase {
    const char* file;
    core::Projection projection;
    core::RenderMode mode;
};

class GpuMatchesCpuReference : public testing::TestWithParam<ReferenceCase> {};

TEST_P(GpuMatchesCpuReference, WithinFortyDecibels) {
    const ReferenceCase& c = GetParam();
    const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / c.file;
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "real data not found at " << path;
    }
    const Volume volume = core::loadRaw(path);
    core::OrbitCamera camera;
    camera.projection = c.projection;
    RenderSettings settings;
    settings.mode = c.mode;
    const TransferFunction ramp;
    const Image gpu = renderGpu(volume, ramp, camera, settings, 96, 96);
    const Image cpu =
        core::renderCpu({volume, ramp, core::defaultValueDomain(volume)}, camera, settings, 96, 96);
    const double decibels = psnr(gpu, cpu);
    RecordProperty("psnr_db", std::to_string(decibels));
    std::printf("%s: PSNR %.1f dB, largest difference %d/255\n",
                testing::UnitTest::GetInstance()->current_test_info()->name(), decibels,
                maxByteDifference(gpu, cpu));
    if (decibels < 40.0) {
        const std::string name =
            std::string(c.file) +
            (c.projection == core::Projection::Perspective ? "-persp" : "-ortho") + "-" +
            core::renderModeName(c.mode);
        ADD_FAILURE() << "PSNR " << decibels << " dB < 40 dB; images in "
                      << writeComparison(name, gpu, cpu);
    }
}

std::vector<ReferenceCase> allReferenceCases() {
    std::vector<ReferenceCase> cases;
    for (const char* file : {"lobster.raw", "head.raw", "cthead16.raw"}) {
        for (const auto projection :
             {core::Projection::Perspective, core::Projection::Orthographic}) {
            for (const auto mode :
                 {core::RenderMode::DirectVolumeRendering,
                  core::RenderMode::MaximumIntensityProjection,
                  core::RenderMode::MinimumIntensityProjection,
                  core::RenderMode::AverageIntensityProjection, core::RenderMode::Isosurface}) {
                cases.push_back({file, projection, mode});
            }
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(RealData, GpuMatchesCpuReference, testing::ValuesIn(allReferenceCases()),
                         [](const testing::TestParamInfo<ReferenceCase>& param) {
                             std::string name = param.param.file;
                             name = name.substr(0, name.find('.'));
                             name += param.param.projection == core::Projection::Perspective
                                         ? "Perspective"
                                         : "Orthographic";
                             const std::string mode = core::renderModeName(param.param.mode);
                             name += mode == "dvr" ? std::string("ShadedDvr")
                                                   : char(std::toupper(mode[0])) + mode.substr(1);
                             return name;
                         });

TEST(GpuRayMarcher, JitterUsesTheSameHashAsTheCpu) {
    const Volume volume = core::makeSheppLogan(48, core::SheppLoganContrast::Modified);
    RenderSettings settings;
    settings.jitter = true;
    const TransferFunction ramp;
    const Image gpu = renderGpu(volume, ramp, core::OrbitCamera(), settings, 64, 64);
    const Image cpu = core::renderCpu({volume, ramp, core::defaultValueDomain(volume)},
                                      core::OrbitCamera(), settings, 64, 64);
    RenderSettings unjittered;
    const Image plain = renderGpu(volume, ramp, core::OrbitCamera(), unjittered, 64, 64);
    EXPECT_GT(psnr(gpu, cpu), 40.0);
    EXPECT_GT(maxByteDifference(gpu, plain), 0);  // jitter did move the samples
}

TEST(GpuRayMarcher, FollowsTheNodeTransformAsTheCpuDoes) {
    // Rotated 40 degrees about (1, 2, 0.5), scaled by 0.8 and moved off centre: the GPU and the
    // CPU must agree, and the picture must differ from the untransformed one.
    const Volume volume = core::makeSheppLogan(48, core::SheppLoganContrast::Modified);
    const TransferFunction ramp;
    const glm::mat4 worldFromLocal =
        glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), {0.2f, -0.1f, 0.1f}),
                               glm::radians(40.0f), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f))),
                   glm::vec3(0.8f));
    HeadlessVolumeRenderer gpu(64, 64);
    gpu.upload(volume, ramp);
    gpu.draw(core::OrbitCamera(), RenderSettings(), worldFromLocal);
    const Image moved = gpu.read();
    gpu.draw(core::OrbitCamera(), RenderSettings());
    const Image still = gpu.read();
    const Image cpu =
        core::renderCpu({volume, ramp, core::defaultValueDomain(volume), worldFromLocal},
                        core::OrbitCamera(), RenderSettings(), 64, 64);
    EXPECT_GT(psnr(moved, cpu), 40.0);
    EXPECT_LT(psnr(moved, still), 30.0);
}

TEST(GpuRayMarcher, EmptySpaceSkippingLeavesThePictureExactlyTheSame) {
    // Thin planes on both sides of brick borders, in an otherwise empty volume (half its bricks
    // stay empty, well above the share at which DVR starts skipping), and a transfer function
    // that shows even the planes' blurred edges.
    const Volume volume = thinPlanesVolume({64, 40, 40});
    const TransferFunction function = thinPlanesFunction();
    RenderSettings frontToBack, backToFront, mip, iso;
    backToFront.compositing = core::Compositing::BackToFront;
    mip.mode = core::RenderMode::MaximumIntensityProjection;
    iso.mode = core::RenderMode::Isosurface;
    for (RenderSettings settings : {frontToBack, backToFront, mip, iso}) {
        for (const float azimuth : {0.0f, 37.0f, 90.0f}) {
            core::OrbitCamera camera;
            camera.azimuthDeg = azimuth;
            settings.emptySpaceSkipping = false;
            const Image plain = renderGpu(volume, function, camera, settings, 64, 64);
            settings.emptySpaceSkipping = true;
            const Image skipping = renderGpu(volume, function, camera, settings, 64, 64);
            EXPECT_EQ(maxByteDifference(plain, skipping), 0) << "azimuth " << azimuth;
        }
    }
}

// The crop box and the clip plane on the GPU: the same picture as the CPU reference
// in every mode and both compositing orders, under a node transform, and skipping on equal to
// skipping off on the thin planes.
TEST(GpuRayMarcher, CutsMatchTheCpuReferenceInEveryMode) {
    const Volume volume = core::makeSheppLogan(48, core::SheppLoganContrast::Modified);
    const TransferFunction ramp = faintRamp();
    const glm::mat4 worldFromLocal =
        glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), glm::vec3(0.3f, 1.0f, 0.0f));
    RenderSettings settings;
    settings.crop = {{0.1f, 0.0f, 0.2f}, {0.9f, 0.7f, 1.0f}};
    settings.clip = {true, glm::normalize(glm::vec3(1.0f, -0.5f, 0.3f)), -0.05f};
    for (const core::RenderMode mode :
         {core::RenderMode::DirectVolumeRendering, core::RenderMode::MaximumIntensityProjection,
          core::RenderMode::MinimumIntensityProjection,
          core::RenderMode::AverageIntensityProjection, core::RenderMode::Isosurface}) {
        for (const core::Compositing order :
             {core::Compositing::FrontToBack, core::Compositing::BackToFront}) {
            settings.mode = mode;
            settings.compositing = order;
            HeadlessVolumeRenderer gpu(64, 64);
            gpu.upload(volume, ramp);
            gpu.draw(core::OrbitCamera(), settings, worldFromLocal);
            const Image cpu =
                core::renderCpu({volume, ramp, core::defaultValueDomain(volume), worldFromLocal},
                                core::OrbitCamera(), settings, 64, 64);
            EXPECT_GT(psnr(gpu.read(), cpu), 40.0) << core::renderModeName(mode);
            if (mode == core::RenderMode::DirectVolumeRendering) {
                // And the cut is really there: without it the picture differs. (The faint ramp
                // leaves the projections of the cut and the whole phantom alike: its minimum
                // is the air either way; the CPU tests check their silhouettes.)
                RenderSettings whole = settings;
                whole.crop = {};
                whole.clip.enabled = false;
                gpu.draw(core::OrbitCamera(), whole, worldFromLocal);
                EXPECT_LT(psnr(gpu.read(), cpu), 30.0);
            }
        }
    }
    const Volume planes = thinPlanesVolume({64, 40, 40});
    RenderSettings cut;
    cut.crop = {{0.2f, 0.1f, 0.0f}, {0.8f, 1.0f, 0.6f}};
    cut.clip = {true, {0.0f, 1.0f, 0.0f}, -0.1f};
    cut.emptySpaceSkipping = false;
    const Image plain = renderGpu(planes, thinPlanesFunction(), core::OrbitCamera(), cut, 64, 64);
    cut.emptySpaceSkipping = true;
    EXPECT_EQ(maxByteDifference(
                  plain, renderGpu(planes, thinPlanesFunction(), core::OrbitCamera(), cut, 64, 64)),
              0);
}

struct RealSkippingCase {
    const char* volume;
    const char* transferFunction;  // relative to the source tree
};

class SkippingOnRealData : public testing::TestWithParam<RealSkippingCase> {};

TEST_P(SkippingOnRealData, LeavesThePictureExactlyTheSame) {
    // Designed transfer functions that leave most bricks empty, so the leaps are long ones
    // (out of whole cubes of empty bricks) as well as single bricks.
    const RealSkippingCase& c = GetParam();
    const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / c.volume;
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "real data not found at " << path;
    }
    const Volume volume = core::loadRaw(path);
    const TransferFunction function =
        core::readTransferFunction(std::filesystem::path(VOXSCOPE_SOURCE_DIR) / c.transferFunction)
            .function;
    RenderSettings frontToBack, backToFront, mip, iso;
    backToFront.compositing = core::Compositing::BackToFront;
    mip.mode = core::RenderMode::MaximumIntensityProjection;
    iso.mode = core::RenderMode::Isosurface;
    for (RenderSettings settings : {frontToBack, backToFront, mip, iso}) {
        core::OrbitCamera camera;
        camera.azimuthDeg = 57.0f;
        settings.emptySpaceSkipping = false;
        const Image plain = renderGpu(volume, function, camera, settings, 80, 80);
        settings.emptySpaceSkipping = true;
        const Image skipping = renderGpu(volume, function, camera, settings, 80, 80);
        EXPECT_EQ(maxByteDifference(plain, skipping), 0)
            << c.volume << ": images in "
            << writeComparison(std::string("skipping-") + c.volume, skipping, plain);
    }
}

INSTANTIATE_TEST_SUITE_P(RealData, SkippingOnRealData,
                         testing::Values(RealSkippingCase{"cthead16.raw", "results/cthead16.json"},
                                         RealSkippingCase{"lobster.raw", "results/lobster.json"},
                                         RealSkippingCase{"foot.raw", "bench/compare/ramp25.json"}),
                         [](const testing::TestParamInfo<RealSkippingCase>& param) {
                             std::string name = param.param.volume;
                             return name.substr(0, name.find('.'));
                         });

// A depth texture of the target's size holding one window depth everywhere.
Texture constantDepthTexture(int width, int height, float depth) {
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const std::vector<float> depths(std::size_t(width) * height, depth);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, width, height, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, depths.data());
    return texture;
}

TEST(GpuRayMarcher, OpaqueSceneDepthEndsRaysAndHidesTheVolumeBehindIt) {
    // Head-on orthographic at distance 3.2, near 0.01, far 13.2: a plane at world z has the
    // window depth (3.2 - z - 0.01) / (13.2 - 0.01). The 16^3 box spans z in [-0.5, 0.5].
    const auto windowDepth = [](float z) { return (3.2f - z - 0.01f) / (13.2f - 0.01f); };
    const float a = 0.1f;
    const Volume volume = constantVolume({16, 16, 16}, 50);
    const TransferFunction function = constantFunction({1.0f, 1.0f, 1.0f, a});
    HeadlessVolumeRenderer gpu(9, 9);
    gpu.upload(volume, function);

    // A plane through the middle: the rays stop after 8 of the 16 voxels.
    const Texture middle = constantDepthTexture(9, 9, windowDepth(0.0f));
    gpu.draw(headOn(), unshaded(), glm::mat4(1.0f), middle.id());
    EXPECT_NEAR(gpu.read().at(4, 4).a, 1.0f - std::pow(1.0f - a, 8.0f), kOneStep);

    // A plane in front of the box hides it entirely.
    const Texture front = constantDepthTexture(9, 9, windowDepth(0.6f));
    gpu.draw(headOn(), unshaded(), glm::mat4(1.0f), front.id());
    EXPECT_EQ(core::toByte(gpu.read().at(4, 4).a), 0);

    // A plane behind the box changes nothing: all 16 voxels.
    const Texture behind = constantDepthTexture(9, 9, windowDepth(-0.6f));
    gpu.draw(headOn(), unshaded(), glm::mat4(1.0f), behind.id());
    EXPECT_NEAR(gpu.read().at(4, 4).a, 1.0f - std::pow(1.0f - a, 16.0f), kOneStep);
}

}  // namespace
}  // namespace voxscope::render
