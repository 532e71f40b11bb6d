// Analytic checks of the CPU reference ray marcher: cases whose answer a person can work out.
#include "core/cpu/cpu_ray_marcher.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/volume/phantom.h"
#include "image_compare.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::ballVolume;
using voxscope::test::constantFunction;
using voxscope::test::constantVolume;
using voxscope::test::faintRamp;
using voxscope::test::gaussianBlob;
using voxscope::test::headOn;
using voxscope::test::insideCamera;
using voxscope::test::opaqueBounds;
using voxscope::test::PixelBounds;
using voxscope::test::unshaded;

TEST(CpuRayMarcher, TransparentVolumeLeavesTheBackgroundExactly) {
    const Volume volume = constantVolume({8, 8, 8}, 100);
    const TransferFunction clear = constantFunction({1.0f, 1.0f, 1.0f, 0.0f});
    RenderSettings settings;
    settings.background = {0.2f, 0.4f, 0.6f};
    const Image image =
        renderCpu({volume, clear, defaultValueDomain(volume)}, OrbitCamera(), settings, 32, 32);
    for (const glm::vec4& pixel : image.pixels) {
        EXPECT_EQ(pixel, glm::vec4(0.2f, 0.4f, 0.6f, 0.0f));
    }
}

TEST(CpuRayMarcher, ConstantVolumeHeadOnGivesTheClosedFormOpacity) {
    // 16 x 16 x 8 voxels: the box is 1 x 1 x 0.5 and each centre ray crosses Z = 8 voxels.
    const Volume volume = constantVolume({16, 16, 8}, 50);
    const float a = 0.1f;
    const glm::vec3 colour{0.8f, 0.5f, 0.25f};
    const TransferFunction function = constantFunction({colour, a});
    for (const float step : {0.5f, 1.0f, 0.25f}) {
        RenderSettings settings = unshaded();
        settings.stepVoxels = step;
        const Image image =
            renderCpu({volume, function, defaultValueDomain(volume)}, headOn(), settings, 9, 9);
        const glm::vec4 centre = image.at(4, 4);
        const float expected = 1.0f - std::pow(1.0f - a, 8.0f);  // 0.5695
        EXPECT_NEAR(centre.a, expected, 1e-5f) << "step " << step;
        // Premultiplied: the colour is c * A over a black background.
        EXPECT_NEAR(centre.r, colour.r * expected, 1e-5f);
        EXPECT_NEAR(centre.g, colour.g * expected, 1e-5f);
        EXPECT_NEAR(centre.b, colour.b * expected, 1e-5f);
    }
}

TEST(CpuRayMarcher, SingleNonZeroEntryIsReadExactly) {
    // The half-texel test: value k must classify with entry k and nothing of its neighbours.
    const int k = 77;
    TransferFunction function = constantFunction(glm::vec4(0.0f));
    function.setEntry(k, {0.2f, 0.6f, 0.9f, 1.0f});
    const Volume volume = constantVolume({8, 8, 8}, std::uint8_t(k));
    const Image image =
        renderCpu({volume, function, defaultValueDomain(volume)}, headOn(), unshaded(), 9, 9);
    EXPECT_EQ(image.at(4, 4), glm::vec4(0.2f, 0.6f, 0.9f, 1.0f));
}

TEST(CpuRayMarcher, SingleNonZeroEntryIsReadExactlyFor16BitData) {
    // Domain [1000, 3550]: entry i sits at value 1000 + 10 i.
    const int k = 200;
    TransferFunction function = constantFunction(glm::vec4(0.0f));
    function.setEntry(k, {0.9f, 0.1f, 0.3f, 1.0f});
    Volume volume({8, 8, 8}, glm::vec3(1.0f), VoxelType::UInt16);
    std::fill(volume.voxels16().begin(), volume.voxels16().end(), std::uint16_t(1000 + 10 * k));
    volume.updateValueRange();
    const Image image =
        renderCpu({volume, function, {1000.0f, 3550.0f}}, headOn(), unshaded(), 9, 9);
    EXPECT_EQ(image.at(4, 4), glm::vec4(0.9f, 0.1f, 0.3f, 1.0f));
}

TEST(CpuRayMarcher, MipOfABrightBallShowsTheTransferFunctionOfItsMaximum) {
    const Volume volume = ballVolume(200, 10);
    RenderSettings settings;
    settings.mode = RenderMode::MaximumIntensityProjection;
    const TransferFunction ramp;
    const Image image =
        renderCpu({volume, ramp, defaultValueDomain(volume)}, headOn(), settings, 15, 15);
    // Ramp: entry 200 is (200/255) in every channel; premultiplied by its own alpha.
    const float v = 200.0f / 255.0f;
    EXPECT_NEAR(image.at(7, 7).r, v * v, 1e-6f);
    EXPECT_NEAR(image.at(7, 7).a, v, 1e-6f);
    // The box spans pixels 2.5 to 12.5 of 15; pixel 6's centre is 0.1 off the axis in x and y,
    // 0.14 from it, inside the ball's radius of 8 / 32 = 0.25. Pixel 3's is 0.57 from the axis:
    // that ray misses the ball, and its maximum is the surrounding 10. Pixel 0 misses the box.
    EXPECT_NEAR(image.at(6, 6).a, v, 1e-6f);
    EXPECT_NEAR(image.at(3, 3).a, 10.0f / 255.0f, 1e-6f);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f));
}

TEST(CpuRayMarcher, AnisotropicSpacingGivesASquareSilhouetteHeadOn) {
    // 64 x 64 x 32 at spacing 1, 1, 2 is a cube; its front face covers a square, which is
    // 1 / 1.5 of the image height at the default ortho height.
    const Volume volume = constantVolume({64, 64, 32}, 255, {1.0f, 1.0f, 2.0f});
    const TransferFunction opaque = constantFunction(glm::vec4(1.0f));
    const Image image =
        renderCpu({volume, opaque, defaultValueDomain(volume)}, headOn(), unshaded(), 90, 90);
    const PixelBounds square = opaqueBounds(image);
    EXPECT_EQ(square.width(), 60);
    EXPECT_EQ(square.height(), 60);
    EXPECT_EQ(square.left, 15);
    EXPECT_EQ(square.top, 15);
}

TEST(CpuRayMarcher, CameraInsideTheVolumeSeesWhatLiesAhead) {
    // 16^3 voxels, so one voxel is 1/16. The eye at z = 0.2 looks towards -z: the centre ray
    // runs from the near plane (0.01 ahead) to the face at z = -0.5, 0.69 long, 11.04 voxels,
    // which the marcher cuts into round(22.08) = 22 half-voxel steps: 11 voxels of opacity.
    const Volume volume = constantVolume({16, 16, 16}, 50);
    const float a = 0.05f;
    const TransferFunction function = constantFunction({1.0f, 1.0f, 1.0f, a});
    const Image image =
        renderCpu({volume, function, defaultValueDomain(volume)}, insideCamera(), unshaded(), 9, 9);
    EXPECT_NEAR(image.at(4, 4).a, 1.0f - std::pow(1.0f - a, 11.0f), 1e-5f);
}

TEST(CpuRayMarcher, FrontToBackAndBackToFrontAgree) {
    const Volume volume = makeMarschnerLobb(32);
    const TransferFunction ramp;
    RenderSettings frontToBack;
    RenderSettings backToFront;
    backToFront.compositing = Compositing::BackToFront;
    const VolumeScene scene{volume, ramp, defaultValueDomain(volume)};
    const Image a = renderCpu(scene, OrbitCamera(), frontToBack, 48, 48);
    const Image b = renderCpu(scene, OrbitCamera(), backToFront, 48, 48);
    // They differ only by what early termination leaves out behind an opacity of 0.99.
    EXPECT_LE(voxscope::test::maxByteDifference(a, b), 2);
}

TEST(CpuRayMarcher, OpacityCorrectionMakesTheStepChangeNoiseNotThePicture) {
    const Volume volume = gaussianBlob();
    const TransferFunction faint = faintRamp();
    const VolumeScene scene{volume, faint, defaultValueDomain(volume)};
    RenderSettings fine = unshaded(), coarse = unshaded();
    fine.stepVoxels = 0.25f;
    coarse.stepVoxels = 1.0f;
    const Image a = renderCpu(scene, OrbitCamera(), fine, 48, 48);
    const Image b = renderCpu(scene, OrbitCamera(), coarse, 48, 48);
    EXPECT_LE(voxscope::test::maxByteDifference(a, b), 2);
}

TEST(CpuRayMarcher, JitterIsAReproducibleFractionPerPixel) {
    EXPECT_EQ(jitterFraction(3, 4), jitterFraction(3, 4));
    EXPECT_NE(jitterFraction(3, 4), jitterFraction(4, 3));
    double sum = 0.0;
    for (unsigned row = 0; row < 64; ++row) {
        for (unsigned column = 0; column < 64; ++column) {
            const float f = jitterFraction(column, row);
            ASSERT_GE(f, 0.0f);
            ASSERT_LT(f, 1.0f);
            sum += f;
        }
    }
    EXPECT_NEAR(sum / 4096.0, 0.5, 0.02);  // spread evenly over [0, 1)
}

TEST(CpuRayMarcher, ThreadCountDoesNotChangeTheImage) {
    const Volume volume = makeSheppLogan(24, SheppLoganContrast::Modified);
    const TransferFunction ramp;
    const VolumeScene scene{volume, ramp, defaultValueDomain(volume)};
    const Image one = renderCpu(scene, OrbitCamera(), RenderSettings(), 33, 17, 1);
    const Image three = renderCpu(scene, OrbitCamera(), RenderSettings(), 33, 17, 3);
    EXPECT_EQ(one.pixels, three.pixels);
}

// An opaque scene of one colour whose surface lies at world depth z everywhere (or nowhere).
struct FlatLayer {
    Image colour;
    std::vector<float> depth;
    FlatLayer(const OrbitCamera& camera, int size, glm::vec3 rgb, std::optional<float> z)
        : colour(size, size, glm::vec4(rgb, 1.0f)),
          depth(std::size_t(size) * std::size_t(size), 1.0f) {
        if (z) {
            const glm::vec4 clip = camera.projectionMatrix(1.0f) * camera.viewMatrix() *
                                   glm::vec4(0.0f, 0.0f, *z, 1.0f);
            std::fill(depth.begin(), depth.end(), clip.z / clip.w * 0.5f + 0.5f);
        }
    }
    OpaqueLayer layer() const { return {colour, depth}; }
};

class CpuRayMarcherOverAScene : public testing::Test {
protected:
    // 16 x 16 x 8 voxels: the box is 1 x 1 x 0.5 (z from -0.25 to 0.25), 8 samples head on.
    Volume m_volume = constantVolume({16, 16, 8}, 50);
    TransferFunction m_function = constantFunction({0.8f, 0.5f, 0.25f, 0.1f});
    OrbitCamera m_camera = headOn();

    Image render(const OpaqueLayer* under) const {
        return renderCpu({m_volume, m_function, defaultValueDomain(m_volume)},
                         m_camera.viewMatrix(), m_camera.projectionMatrix(1.0f), unshaded(), 9, 9,
                         0, under);
    }
};

TEST_F(CpuRayMarcherOverAScene, AnEmptySceneOfTheBackgroundColourChangesNothing) {
    const Image plain =
        renderCpu({m_volume, m_function, defaultValueDomain(m_volume)}, m_camera, unshaded(), 9, 9);
    const FlatLayer empty(m_camera, 9, unshaded().background, std::nullopt);
    const OpaqueLayer layer = empty.layer();
    EXPECT_EQ(render(&layer).pixels, plain.pixels);
    EXPECT_EQ(render(nullptr).pixels, plain.pixels);
}

TEST_F(CpuRayMarcherOverAScene, ASurfaceInFrontOfTheVolumeHidesIt) {
    const FlatLayer wall(m_camera, 9, {0.0f, 1.0f, 0.0f}, 0.3f);
    const OpaqueLayer layer = wall.layer();
    EXPECT_EQ(render(&layer).at(4, 4), glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
}

TEST_F(CpuRayMarcherOverAScene, ASurfaceHalfWayThroughKeepsTheSamplesInFrontOfIt) {
    // The surface at z = 0 leaves the 4 samples at z = 0.21875 ... 0.03125: 1 - 0.9^4 of opacity,
    // and the surface's colour shows through the rest.
    const glm::vec3 wallColour{0.0f, 0.0f, 1.0f};
    const FlatLayer wall(m_camera, 9, wallColour, 0.0f);
    const OpaqueLayer layer = wall.layer();
    const glm::vec4 centre = render(&layer).at(4, 4);
    const float alpha = 1.0f - std::pow(0.9f, 4.0f);
    EXPECT_NEAR(centre.a, alpha, 1e-5f);
    EXPECT_NEAR(centre.r, 0.8f * alpha, 1e-5f);
    EXPECT_NEAR(centre.b, 0.25f * alpha + (1.0f - alpha) * wallColour.b, 1e-5f);
}

}  // namespace
}  // namespace voxscope::core
