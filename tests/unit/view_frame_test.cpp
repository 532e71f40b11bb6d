#include "core/scene/view_frame.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "core/cpu/cpu_view_layers.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::constantFunction;
using voxscope::test::constantVolume;

// Writes down which layers composeView asks for, in order.
class RecordedLayers final : public ViewLayers {
public:
    void drawOpaqueScene(const ViewFrame&) override { calls.push_back("scene"); }
    void drawVolumeOverScene(const ViewFrame&) override { calls.push_back("volume"); }
    std::vector<std::string> calls;
};

ViewFrame frameWithVolumeNode() {
    ViewFrame frame;
    frame.volumeNode = frame.scene.add(NodeKind::Volume, "volume");
    frame.volume.volume = std::make_shared<const Volume>(constantVolume({4, 4, 4}, 200));
    return frame;
}

TEST(ViewFrame, TheOpaqueSceneComesFirstThenTheVolumeOverIt) {
    RecordedLayers layers;
    composeView(layers, frameWithVolumeNode());
    EXPECT_EQ(layers.calls, (std::vector<std::string>{"scene", "volume"}));
}

TEST(ViewFrame, WithoutVolumeDataOrAVolumeNodeOnlyTheSceneIsDrawn) {
    ViewFrame noData = frameWithVolumeNode();
    noData.volume.volume = nullptr;
    ViewFrame nodeRemoved = frameWithVolumeNode();
    nodeRemoved.scene.remove(nodeRemoved.volumeNode);
    for (const ViewFrame& frame : {noData, nodeRemoved}) {
        RecordedLayers layers;
        composeView(layers, frame);
        EXPECT_EQ(layers.calls, std::vector<std::string>{"scene"});
    }
}

TEST(ViewFrame, TheDrawSizeIsTheScaledFullSizeAndAtLeastOnePixel) {
    ViewFrame frame;
    frame.fullSize = {401, 300};
    frame.scale = 0.25f;
    EXPECT_EQ(frame.drawSize(), glm::ivec2(100, 75));
    frame.fullSize = {3, 2};
    EXPECT_EQ(frame.drawSize(), glm::ivec2(1, 1));
}

// Looking down -z at an opaque red volume (unshaded) with a small cube in front of its centre:
// the corners show the background exactly, the box red, and the centre the cube, since the
// volume's rays end at the cube's depth.
TEST(CpuViewLayers, TheVolumeIsDrawnOverTheSceneAndStopsAtItsDepth) {
    ViewFrame frame = frameWithVolumeNode();
    frame.transferFunction = constantFunction({1.0f, 0.0f, 0.0f, 1.0f});
    frame.settings.shading = false;
    frame.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
    frame.orthographic = true;
    frame.fullSize = {64, 64};
    frame.background = {0.0f, 0.0f, 1.0f};

    const Image volumeOnly = drawViewOnCpu(frame);
    ASSERT_EQ(volumeOnly.width, 64);
    EXPECT_EQ(volumeOnly.at(0, 0), glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
    EXPECT_NEAR(volumeOnly.at(32, 32).r, 1.0f, 1e-5f);
    EXPECT_NEAR(volumeOnly.at(32, 32).b, 0.0f, 1e-5f);

    Transform inFront;
    inFront.translation = {0.0f, 0.0f, 0.8f};
    inFront.scale = glm::vec3(0.2f);
    frame.scene.add(NodeKind::Cube, "cube", kNoNode, inFront);
    const Image withCube = drawViewOnCpu(frame);
    const glm::vec4 centre = withCube.at(32, 32);
    EXPECT_LT(centre.r, 0.99f) << "the volume was drawn over the cube in front of it";
    EXPECT_NEAR(centre.r, centre.g, 1e-5f);  // the cube's grey, no red of the volume behind it
    EXPECT_NEAR(withCube.at(16, 32).r, 1.0f, 1e-5f);  // beside the cube, the volume still
}

}  // namespace
}  // namespace voxscope::core
