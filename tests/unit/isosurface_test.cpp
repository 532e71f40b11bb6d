// The isosurface mode on a volume whose surface a person can work out: a distance
// field, value 200 - 5 d at d voxels from the centre, whose iso value 125 is the sphere of
// radius 15 voxels. Its silhouette, its depth, the shading where it faces the light; skipping
// and compositing order leave the picture as it is; the fast CPU caster against the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/cpu/ray_queries.h"
#include "core/volume/brick_grid.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

constexpr int kVoxels = 48;          // a side of the distance field
constexpr float kRadius = 15.0f;     // voxels: where 200 - 5 d = 125
constexpr float kIsoValue = 125.0f;  // raw units = data units (no rescale)
constexpr int kPixels = 72;          // head on, ortho height 1.5 = 72 voxels: one a pixel

Volume distanceField() {
    Volume volume({kVoxels, kVoxels, kVoxels}, glm::vec3(1.0f), VoxelType::UInt8);
    const glm::vec3 centre(float(kVoxels - 1) / 2.0f);
    for (int z = 0; z < kVoxels; ++z) {
        for (int y = 0; y < kVoxels; ++y) {
            for (int x = 0; x < kVoxels; ++x) {
                const float d = glm::length(glm::vec3(x, y, z) - centre);
                volume.voxels8()[volume.index(x, y, z)] =
                    std::uint8_t(std::lround(std::max(200.0f - 5.0f * d, 0.0f)));
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

RenderSettings isoSettings() {
    RenderSettings settings;
    settings.mode = RenderMode::Isosurface;
    settings.isoValue = kIsoValue;
    settings.background = {0.1f, 0.2f, 0.3f};
    return settings;
}

struct Rendered {
    Image reference, fast;
};

Rendered renderBoth(const Volume& volume, const TransferFunction& function,
                    const RenderSettings& settings, const OrbitCamera& camera, int size) {
    std::optional<BrickGrid> bricks;
    VolumeScene scene{volume, function, defaultValueDomain(volume)};
    if (settings.emptySpaceSkipping) {
        scene.bricks = &bricks.emplace(volume);
    }
    return {renderCpu(scene, camera, settings, size, size),
            renderFast(scene, camera, settings, size, size)};
}

// How many pixels differ at all.
int differingPixels(const Image& a, const Image& b) {
    int count = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        count += a.pixels[i] != b.pixels[i] ? 1 : 0;
    }
    return count;
}

// Pixel centre (column, row) in voxels from the image centre.
float pixelRadiusVoxels(int column, int row) {
    const float half = float(kPixels) / 2.0f;
    const glm::vec2 offset(float(column) + 0.5f - half, float(row) + 0.5f - half);
    return glm::length(offset) * 1.5f * float(kVoxels) / float(kPixels);
}

TEST(Isosurface, ASphereOfKnownRadiusShowsAsADiscOfThatRadius) {
    const Volume volume = distanceField();
    const Rendered pictures =
        renderBoth(volume, TransferFunction(), isoSettings(), test::headOn(), kPixels);
    int inside = 0;
    int outside = 0;
    for (int row = 0; row < kPixels; ++row) {
        for (int column = 0; column < kPixels; ++column) {
            const float r = pixelRadiusVoxels(column, row);
            const float alpha = pictures.reference.at(column, row).a;
            if (r < kRadius - 1.0f) {
                EXPECT_EQ(alpha, 1.0f) << "inside the disc at " << column << ", " << row;
                ++inside;
            } else if (r > kRadius + 1.0f) {
                EXPECT_EQ(alpha, 0.0f) << "outside the disc at " << column << ", " << row;
                ++outside;
            }
        }
    }
    EXPECT_GT(inside, 550);    // pi 14^2 = 616
    EXPECT_GT(outside, 4000);  // 72^2 - pi 16^2 = 4380
}

// The ray through the middle meets the sphere head on: the normal points at the headlight, so
// the colour is the iso value's colour times ambient + diffuse, plus the whole specular.
TEST(Isosurface, WhereTheSurfaceFacesTheLightItIsLitFully) {
    const Volume volume = distanceField();
    TransferFunction function = test::constantFunction({0.5f, 0.25f, 0.75f, 0.0f});
    const RenderSettings settings = isoSettings();
    const Rendered pictures = renderBoth(volume, function, settings, test::headOn(), kPixels);
    // The four pixels around the centre: their rays are half a pixel off the axis, where the
    // normal leans by asin(0.75 / 15), which takes cos to 0.9987.
    const glm::vec4 pixel = pictures.reference.at(kPixels / 2, kPixels / 2);
    const PhongMaterial& m = settings.phong;
    const glm::vec3 expected =
        glm::vec3(0.5f, 0.25f, 0.75f) * (m.ambient + m.diffuse) + glm::vec3(m.specular);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(pixel[c], expected[c], 0.01f) << "channel " << c;
    }
    EXPECT_EQ(pixel.a, 1.0f);  // opaque, although the function's opacity is 0
}

TEST(Isosurface, TheDepthPickingFindsIsTheSphereFront) {
    const Volume volume = distanceField();
    const TransferFunction function;
    const VolumeScene scene{volume, function, defaultValueDomain(volume)};
    const Ray ray{{0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, -1.0f}};
    const std::optional<float> distance = visibleDistance(scene, isoSettings(), ray, 0.5f);
    ASSERT_TRUE(distance.has_value());
    // The box is 1 wide in local units: 48 voxels; the sphere's front at z = 15 / 48.
    EXPECT_NEAR(*distance, 2.0f - kRadius / float(kVoxels), 0.25f / float(kVoxels));
}

TEST(Isosurface, NoCrossingShowsTheBackground) {
    const Volume volume = distanceField();
    RenderSettings settings = isoSettings();
    settings.isoValue = 250.0f;  // above every value
    const Rendered pictures =
        renderBoth(volume, TransferFunction(), settings, test::headOn(), kPixels);
    for (const glm::vec4& pixel : pictures.reference.pixels) {
        EXPECT_EQ(pixel, glm::vec4(settings.background, 0.0f));
    }
}

// Without an iso value the middle of the volume's [min, max] is used: 98 for 0..196 (0 in the
// corners; 196 next to the centre, which lies between voxels, 0.87 voxels from the nearest).
TEST(Isosurface, TheDefaultIsoValueIsTheMiddleOfTheRange) {
    const Volume volume = distanceField();
    RenderSettings settings;
    ASSERT_EQ(volume.valueRange().min, 0);
    ASSERT_EQ(volume.valueRange().max, 196);
    EXPECT_EQ(isoStoredValue(settings, volume), 98.0f);
    Volume rescaled = distanceField();
    rescaled.setUnits({-1024.0, 2.0});
    settings.isoValue = -774.0f;  // data value of stored 125
    EXPECT_EQ(isoStoredValue(settings, rescaled), 125.0f);
    EXPECT_EQ(isoDataValue(settings, rescaled), -774.0f);
    settings.isoValue.reset();
    EXPECT_EQ(isoDataValue(settings, rescaled), -828.0f);  // -1024 + 2 * 98
}

// Leaping over the bricks that hold no crossing reads every step that could cross with the
// same two values, so the picture is exactly the same; so is it in either compositing order
// (there is one surface point a ray). With crops and clips that start rays inside the sphere.
TEST(Isosurface, SkippingAndCompositingOrderLeaveThePictureAsItIs) {
    const Volume shepp = makeSheppLogan(40, SheppLoganContrast::Modified);
    const Volume field = distanceField();
    OrbitCamera oblique;
    oblique.azimuthDeg = 35.0f;
    oblique.elevationDeg = 25.0f;
    for (const Volume* volume : {&field, &shepp}) {
        for (const int cut : {0, 1, 2}) {
            RenderSettings settings = isoSettings();
            settings.isoValue = volume == &field ? kIsoValue : 60.0f;
            settings.jitter = true;
            if (cut == 1) {
                settings.crop = {{0.2f, 0.0f, 0.1f}, {1.0f, 0.55f, 0.8f}};
            } else if (cut == 2) {
                settings.clip = {true, {0.3f, -0.5f, 0.8f}, 0.05f};
            }
            settings.emptySpaceSkipping = false;
            const Rendered plain = renderBoth(*volume, TransferFunction(), settings, oblique, 48);
            settings.emptySpaceSkipping = true;
            const Rendered skipping =
                renderBoth(*volume, TransferFunction(), settings, oblique, 48);
            settings.compositing = Compositing::BackToFront;
            const Rendered backToFront =
                renderBoth(*volume, TransferFunction(), settings, oblique, 48);
            SCOPED_TRACE("cut " + std::to_string(cut));
            EXPECT_EQ(differingPixels(skipping.reference, plain.reference), 0);
            EXPECT_EQ(differingPixels(skipping.fast, plain.fast), 0);
            EXPECT_EQ(differingPixels(backToFront.reference, skipping.reference), 0);
            EXPECT_EQ(differingPixels(backToFront.fast, skipping.fast), 0);
            EXPECT_GE(test::psnr(skipping.fast, skipping.reference), 40.0);
        }
    }
}

TEST(Isosurface, TheModeHasItsName) {
    EXPECT_EQ(std::string(renderModeName(RenderMode::Isosurface)), "iso");
    EXPECT_EQ(renderModeNamed("iso"), RenderMode::Isosurface);
}

}  // namespace
}  // namespace voxscope::core
