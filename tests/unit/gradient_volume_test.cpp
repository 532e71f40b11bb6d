#include "core/volume/gradient_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/volume/phantom.h"
#include "glm_expect.h"
#include "image_compare.h"

namespace voxscope::core {
namespace {

// A 16-bit ramp along one axis: value = slope * coordinate on that axis.
Volume rampVolume(glm::ivec3 dims, int axis, int slope, glm::vec3 spacing = glm::vec3(1.0f)) {
    Volume volume(dims, spacing, VoxelType::UInt16);
    for (int z = 0; z < dims.z; ++z) {
        for (int y = 0; y < dims.y; ++y) {
            for (int x = 0; x < dims.x; ++x) {
                volume.voxels16()[volume.index(x, y, z)] =
                    std::uint16_t(slope * glm::ivec3(x, y, z)[axis]);
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

glm::vec3 decodedAt(const GradientVolume& gradients, glm::ivec3 voxel) {
    return decodeGradient(gradients.sample(glm::vec3(voxel)));
}

// The length is stored as the square root of a fraction in one byte: a length L comes back
// within about 2 sqrt(L) / 255 of itself.
float lengthTolerance(float length) { return 2.0f * std::sqrt(length) / 255.0f + 1e-6f; }

TEST(GradientVolume, RampAlongXGivesItsSlopeAsAFractionOfTheRange) {
    // 10 voxels, slope 3: values 0..27, range 27; interior difference 6 over 2 voxels.
    const GradientVolume gradients(rampVolume({10, 4, 4}, 0, 3));
    EXPECT_FLOAT_EQ(gradients.valueRange(), 27.0f);
    const glm::u8vec4 texel = gradients.texels()[5 + 10 * (1 + 4 * 1)];
    EXPECT_EQ(texel.r, 255);  // direction +x: 1 / 2 + 1 / 2
    EXPECT_EQ(texel.g, 128);  // 0: 1 / 2, rounded up
    EXPECT_EQ(texel.b, 128);
    const float expected = 3.0f / 27.0f;
    const glm::vec3 gradient = decodedAt(gradients, {5, 1, 1});
    EXPECT_NEAR(gradient.x, expected, lengthTolerance(expected));
    EXPECT_NEAR(gradient.y, 0.0f, 0.01f * expected);
    EXPECT_NEAR(gradient.z, 0.0f, 0.01f * expected);
}

TEST(GradientVolume, BordersUseTheClampedNeighbourAsATextureWould) {
    // At x = 0 the left neighbour is x = 0 itself: difference 3 over 2 voxels, half the slope.
    const GradientVolume gradients(rampVolume({10, 4, 4}, 0, 3));
    const float expected = 1.5f / 27.0f;
    EXPECT_NEAR(decodedAt(gradients, {0, 2, 2}).x, expected, lengthTolerance(expected));
    EXPECT_NEAR(decodedAt(gradients, {9, 2, 2}).x, expected, lengthTolerance(expected));
}

TEST(GradientVolume, SpacingScalesTheDifferencesPerSmallestSpacing) {
    // Along z with spacing 2 (x and y 1): one z voxel is two units of the smallest spacing,
    // so the slope 4 per voxel is 2 per unit. Values 0..28, range 28.
    const GradientVolume gradients(rampVolume({4, 4, 8}, 2, 4, {1.0f, 1.0f, 2.0f}));
    const float expected = 2.0f / 28.0f;
    const glm::vec3 gradient = decodedAt(gradients, {1, 1, 4});
    EXPECT_NEAR(gradient.z, expected, lengthTolerance(expected));
    EXPECT_NEAR(gradient.x, 0.0f, 0.01f * expected);
}

TEST(GradientVolume, FlatRegionsDecodeToZero) {
    Volume volume({6, 6, 6}, glm::vec3(1.0f), VoxelType::UInt8);
    // The constructor leaves the voxels uninitialised (volume.h): without the fill the test saw
    // whatever an earlier test had freed there (valueRange 245 when run after the others).
    std::fill(volume.voxels8().begin(), volume.voxels8().end(), std::uint8_t(0));
    volume.updateValueRange();
    const GradientVolume gradients(volume);
    EXPECT_EQ(decodedAt(gradients, {3, 3, 3}), glm::vec3(0.0f));
    EXPECT_EQ(gradients.valueRange(), 1.0f);  // no division by a zero range
}

TEST(GradientVolume, SlabsAreTheWholeVolumesSlices) {
    // The texels of slices 3..6 of a 7 x 5 x 9 volume, made alone (as the GPU upload makes them
    // a slab at a time), are the whole GradientVolume's texels of those slices, the first and
    // last slabs at the clamped borders included.
    Volume volume = rampVolume({7, 5, 9}, 2, 11);
    for (std::uint64_t i = 0; i < volume.voxelCount(); ++i) {
        volume.voxels16()[i] = std::uint16_t(volume.voxels16()[i] + (i * 37) % 50);
    }
    volume.updateValueRange();
    const GradientVolume whole(volume);
    EXPECT_EQ(GradientVolume::valueRangeFor(volume), whole.valueRange());
    const std::size_t slice = 7 * 5;
    for (const auto& [zBegin, zEnd] : {std::pair{0, 3}, std::pair{3, 7}, std::pair{7, 9}}) {
        std::vector<glm::u8vec4> slab(slice * std::size_t(zEnd - zBegin));
        GradientVolume::encodeGradientSlab(volume, zBegin, zEnd, slab.data());
        const auto first = whole.texels().begin() + std::ptrdiff_t(slice * zBegin);
        EXPECT_TRUE(std::equal(slab.begin(), slab.end(), first)) << zBegin << ".." << zEnd;
    }
}

TEST(GradientVolume, SampleInterpolatesTheTexelsTrilinearly) {
    const GradientVolume gradients(rampVolume({10, 4, 4}, 0, 3));
    const glm::vec4 a = gradients.sample({0.0f, 1.0f, 1.0f});
    const glm::vec4 b = gradients.sample({1.0f, 1.0f, 1.0f});
    voxscope::test::expectNear(glm::vec3(gradients.sample({0.5f, 1.0f, 1.0f})),
                               glm::vec3(0.5f * (a + b)), 1e-6f);
    EXPECT_NEAR(gradients.sample({0.5f, 1.0f, 1.0f}).a, 0.5f * (a.a + b.a), 1e-6f);
}

TEST(GradientVolume, ShadedPictureIsCloseToTheOnTheFlyGradients) {
    // Both are central differences with h = 1; they differ only by the order of interpolating
    // and differencing and by the 8-bit encoding, which a person cannot tell apart.
    const Volume volume = makeSheppLogan(64, SheppLoganContrast::Modified);
    const TransferFunction ramp;
    RenderSettings precomputed, onTheFly;
    onTheFly.gradients = Gradients::OnTheFly;
    const VolumeScene scene{volume, ramp, defaultValueDomain(volume)};
    const Image a = renderCpu(scene, OrbitCamera{}, precomputed, 64, 64);
    const Image b = renderCpu(scene, OrbitCamera{}, onTheFly, 64, 64);
    EXPECT_GT(voxscope::test::psnr(a, b), 35.0);
    EXPECT_GT(voxscope::test::maxByteDifference(a, b), 0);  // the two paths really differ
}

}  // namespace
}  // namespace voxscope::core
