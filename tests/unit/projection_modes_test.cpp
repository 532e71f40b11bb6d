// Minimum and average intensity projection on volumes whose pictures a person can
// work out: each ray's smallest value, or the mean of its samples, shown in its transfer-function
// colour; the fast CPU caster the same as the reference, pixel for pixel.
#include <gtest/gtest.h>

#include <optional>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/io/scene_io.h"
#include "core/volume/brick_grid.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

constexpr int kSize = 15;  // head on, orthographic height 1.5: the box covers the middle 10

RenderSettings projection(RenderMode mode) {
    RenderSettings settings;
    settings.mode = mode;
    settings.background = {0.1f, 0.2f, 0.3f};
    return settings;
}

struct Pictures {
    Image reference, fast;
};

Pictures renderBoth(const Volume& volume, const TransferFunction& function,
                    const RenderSettings& settings, const OrbitCamera& camera, int size) {
    const BrickGrid bricks(volume);
    VolumeScene scene{volume, function, defaultValueDomain(volume)};
    scene.bricks = &bricks;
    return {renderCpu(scene, camera, settings, size, size),
            renderFast(scene, camera, settings, size, size)};
}

// What a pixel whose ray projects to `value` shows: the colour, premultiplied, over the
// background, and the opacity.
glm::vec4 expectedPixel(const Volume& volume, const TransferFunction& function, float value,
                        glm::vec3 background) {
    const glm::vec4 rgba = function.classify(value, defaultValueDomain(volume));
    return {glm::vec3(rgba) * rgba.a + (1.0f - rgba.a) * background, rgba.a};
}

void expectPixel(const Image& image, int column, int row, glm::vec4 expected) {
    const glm::vec4 pixel = image.at(column, row);
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(pixel[c], expected[c], 1e-5f) << "pixel " << column << ", " << row;
    }
}

// A slab two voxels thick of 40 in a volume of 200, across every ray head on: the smallest
// value on each ray is 40 exactly (samples between voxels 15 and 16 read 40 unmixed).
TEST(MinimumIntensityProjection, AThinDarkSlabIsWhatEveryRayShows) {
    const Volume volume = test::slabVolume(200, 40, 15, 17);
    const TransferFunction function = test::distinctFunction();
    const RenderSettings settings = projection(RenderMode::MinimumIntensityProjection);
    const Pictures pictures = renderBoth(volume, function, settings, test::headOn(), kSize);
    const glm::vec4 slab = expectedPixel(volume, function, 40.0f, settings.background);
    for (const int at : {4, 7, 10}) {
        expectPixel(pictures.reference, at, 7, slab);
    }
    expectPixel(pictures.reference, 0, 0, {settings.background, 0.0f});  // beside the box
    EXPECT_EQ(pictures.fast.pixels, pictures.reference.pixels);
}

// Front half 0, back half 200 along every ray head on: the samples (at a half voxel, the ramp
// between voxels 15 and 16 read symmetrically) average to 100 exactly.
TEST(AverageIntensityProjection, TwoHalvesAverageToTheMiddleValue) {
    const Volume volume = test::slabVolume(0, 200, 16, 32);
    const TransferFunction function = test::distinctFunction();
    const RenderSettings settings = projection(RenderMode::AverageIntensityProjection);
    const Pictures pictures = renderBoth(volume, function, settings, test::headOn(), kSize);
    const glm::vec4 middle = expectedPixel(volume, function, 100.0f, settings.background);
    for (const int at : {4, 7, 10}) {
        expectPixel(pictures.reference, at, 7, middle);
    }
    EXPECT_EQ(pictures.fast.pixels, pictures.reference.pixels);
}

TEST(ProjectionModes, TheFastCasterMatchesTheReferenceOnThePhantom) {
    const Volume volume = makeSheppLogan(48, SheppLoganContrast::Modified);
    for (const RenderMode mode :
         {RenderMode::MinimumIntensityProjection, RenderMode::AverageIntensityProjection}) {
        RenderSettings settings = projection(mode);
        settings.jitter = true;
        const Pictures pictures =
            renderBoth(volume, test::distinctFunction(), settings, OrbitCamera(), 48);
        EXPECT_GE(test::psnr(pictures.fast, pictures.reference), 40.0) << renderModeName(mode);
    }
}

TEST(ProjectionModes, HaveNamesTheSceneFileAndTheCommandLineShare) {
    for (const RenderMode mode :
         {RenderMode::DirectVolumeRendering, RenderMode::MaximumIntensityProjection,
          RenderMode::MinimumIntensityProjection, RenderMode::AverageIntensityProjection,
          RenderMode::Isosurface}) {
        EXPECT_EQ(renderModeNamed(renderModeName(mode)), mode);
    }
    EXPECT_EQ(std::string(renderModeName(RenderMode::MinimumIntensityProjection)), "minip");
    EXPECT_EQ(std::string(renderModeName(RenderMode::AverageIntensityProjection)), "average");
    EXPECT_EQ(renderModeNamed("xray"), std::nullopt);
}

}  // namespace
}  // namespace voxscope::core
