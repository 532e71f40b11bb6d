// The frames the commands draw (core/scene/still_frame.h): one rule for the data every
// renderer gets, and a volume placed as the application places it.
#include "core/scene/still_frame.h"

#include <gtest/gtest.h>

#include "core/cpu/cpu_view_layers.h"
#include "core/volume/phantom.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::constantVolume;

std::shared_ptr<const Volume> smallVolume() {
    return std::make_shared<const Volume>(constantVolume({4, 4, 4}, 200));
}

TEST(StillVolume, PrecomputesGradientsOnlyWhereTheSettingsReadThem) {
    RenderSettings shaded;  // DVR, shading on, precomputed, h = 1: they are read
    EXPECT_TRUE(stillVolume(smallVolume(), shaded).gradients);

    RenderSettings onTheFly = shaded;
    onTheFly.gradients = Gradients::OnTheFly;
    EXPECT_FALSE(stillVolume(smallVolume(), onTheFly).gradients);

    RenderSettings wideStep = shaded;
    wideStep.gradientStepVoxels = 2.0f;  // the precomputed texels hold h = 1 only
    EXPECT_FALSE(stillVolume(smallVolume(), wideStep).gradients);

    RenderSettings unshaded = shaded;
    unshaded.shading = false;
    EXPECT_FALSE(stillVolume(smallVolume(), unshaded).gradients);
}

TEST(StillVolume, MakesBricksOnlyForEmptySpaceSkipping) {
    RenderSettings skipping;
    EXPECT_TRUE(stillVolume(smallVolume(), skipping).bricks);
    skipping.emptySpaceSkipping = false;
    EXPECT_FALSE(stillVolume(smallVolume(), skipping).bricks);
    // A version other than a fresh SharedVolume's 0, so that the GPU uploads it.
    EXPECT_NE(stillVolume(smallVolume(), skipping).version, 0u);
}

TEST(VolumeAloneScene, ARawVolumeStandsUnturnedWithItsNormalizedBox) {
    const Volume volume = constantVolume({8, 4, 2}, 10);
    NodeId node = kNoNode;
    const Scene scene = volumeAloneScene(volume, node);
    ASSERT_NE(node, kNoNode);
    EXPECT_EQ(scene.node(node).kind, NodeKind::Volume);
    EXPECT_EQ(scene.worldMatrix(node), glm::mat4(1.0f));
    // Longest side 1, the others in proportion (contracts section 1).
    EXPECT_EQ(scene.node(node).boxExtent, glm::vec3(1.0f, 0.5f, 0.25f));
}

TEST(StillFrame, DrawsOnTheCpuAsTheVolumeAlone) {
    // Seen head-on, a frame of a volume alone over a red background: where the rays miss the
    // volume the pixel is the background exactly, with no opacity.
    const auto volume = std::make_shared<const Volume>(makeSheppLogan(16));
    NodeId node = kNoNode;
    Scene scene = volumeAloneScene(*volume, node);
    RenderSettings settings;
    settings.background = {1.0f, 0.0f, 0.0f};
    OrbitCamera camera;
    camera.azimuthDeg = 0.0f;
    camera.elevationDeg = 0.0f;
    const ViewFrame frame =
        stillFrame(std::move(scene), node, stillVolume(volume, settings), TransferFunction(),
                   defaultValueDomain(*volume), settings, orbitView(camera, 32, 24));
    EXPECT_EQ(frame.drawSize(), glm::ivec2(32, 24));
    EXPECT_EQ(frame.background, settings.background);
    for (const CpuMarcher marcher : {CpuMarcher::Fast, CpuMarcher::Reference}) {
        const Image picture = drawViewOnCpu(frame, marcher, 1);
        ASSERT_EQ(picture.width, 32);
        EXPECT_EQ(picture.at(0, 0), glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
        EXPECT_GT(picture.at(16, 12).a, 0.0f);  // the phantom's middle
    }
}

}  // namespace
}  // namespace voxscope::core
