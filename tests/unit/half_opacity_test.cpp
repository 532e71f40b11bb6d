// halfOpacityValue: the value a click on the volume finds for a new transfer-function peak.
#include <gtest/gtest.h>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/ray_queries.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

// 32^3: air (0) for z < 8, a faint slab of 150 for z in [8, 16), an opaque one of 250 above.
// The box is [-0.5, 0.5]^3 with voxel z growing along local +z.
Volume threeLayers() {
    Volume volume({32, 32, 32}, glm::vec3(1.0f), VoxelType::UInt8);
    for (int z = 0; z < 32; ++z) {
        const std::uint8_t value = z < 8 ? 0 : z < 16 ? 150 : 250;
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                volume.voxels8()[volume.index(x, y, z)] = value;
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

// Clear below 100, green of opacity 0.1 a voxel up to 200, opaque red above.
TransferFunction layerFunction() {
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        function.setEntry(i, i < 100   ? glm::vec4(0.0f)
                             : i < 200 ? glm::vec4(0.0f, 1.0f, 0.0f, 0.1f)
                                       : glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    }
    return function;
}

const Ray kFromAbove{{0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}};
const Ray kFromBelow{{0.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 1.0f}};

std::optional<float> valueOf(const Volume& volume, const TransferFunction& function, const Ray& ray,
                             RenderMode mode = RenderMode::DirectVolumeRendering) {
    RenderSettings settings;
    settings.mode = mode;
    const VolumeScene scene{volume, function, defaultValueDomain(volume)};
    return halfOpacityValue(scene, settings, ray);
}

TEST(HalfOpacityValue, AnOpaqueSlabBehindAirGivesItsValue) {
    const Volume volume = test::slabVolume(0, 200, 0, 16);  // air for z >= 16
    TransferFunction ramp;
    EXPECT_EQ(valueOf(volume, ramp, kFromAbove), 200.0f);
}

TEST(HalfOpacityValue, HalfOfTheFinalOpacityIsReachedInTheFirstSlabThatGivesIt) {
    const Volume volume = threeLayers();
    // From above, the opaque 250 comes first: the first sample has all the opacity.
    EXPECT_EQ(valueOf(volume, layerFunction(), kFromAbove), 250.0f);
    // From below, 8 voxels of 0.1 give 1 - 0.9^8 = 0.57 before the opaque layer: half of the
    // final opacity (1) is reached inside the faint slab, 6.6 voxels into it.
    EXPECT_EQ(valueOf(volume, layerFunction(), kFromBelow), 150.0f);
}

TEST(HalfOpacityValue, MipAndATransparentFunctionGiveTheLargestValue) {
    const Volume volume = threeLayers();
    EXPECT_EQ(valueOf(volume, layerFunction(), kFromBelow, RenderMode::MaximumIntensityProjection),
              250.0f);
    const TransferFunction clear = test::constantFunction(glm::vec4(0.0f));
    EXPECT_EQ(valueOf(volume, clear, kFromBelow), 250.0f);
}

TEST(HalfOpacityValue, AFaintRayGivesItsLargestValue) {
    // Opacity 0.001 a voxel everywhere: the ray's final opacity is 1 - 0.999^32 = 0.03, under
    // kSeenOpacity. Half of it would be reached half way, in the faint slab (about 150); the
    // picture there is mostly background, so the click means the ray's largest value.
    TransferFunction haze = test::constantFunction(glm::vec4(1.0f, 1.0f, 1.0f, 0.001f));
    EXPECT_EQ(valueOf(threeLayers(), haze, kFromBelow), 250.0f);
}

TEST(HalfOpacityValue, ARayThatMissesTheBoxFindsNothing) {
    const Volume volume = threeLayers();
    EXPECT_FALSE(valueOf(volume, layerFunction(), {{2.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}}));
}

}  // namespace
}  // namespace voxscope::core
