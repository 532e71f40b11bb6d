// Picking the volume where it is visible: a click selects what the picture shows,
// the primitive in front of the visible data or the data itself, and sees through the
// volume's transparent parts.
#include <gtest/gtest.h>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/ray_queries.h"
#include "core/scene/picking.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::ballVolume;

// A ray along -z from z = 5 through (x, y).
Ray downZ(float x, float y) { return {{x, y, 5.0f}, {0.0f, 0.0f, -1.0f}}; }

// Opaque white from entry 100 up, clear below: the ball of 200 shows, its surroundings of 0
// do not.
TransferFunction stepFunction() {
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        function.setEntry(i, i >= 100 ? glm::vec4(1.0f) : glm::vec4(0.0f));
    }
    return function;
}

Transform at(glm::vec3 translation, float scale) {
    Transform transform;
    transform.translation = translation;
    transform.scale = glm::vec3(scale);
    return transform;
}

class VisiblePicking : public ::testing::Test {
protected:
    // The 32^3 volume fills the box [-0.5, 0.5]^3 (longest side 1); its ball of radius 8
    // voxels is a sphere of radius 0.25 about the origin.
    VisiblePicking() : m_volumeNode(m_scene.add(NodeKind::Volume, "ball")) {}

    std::optional<PickHit> pickVisible(const Ray& ray) const {
        const VolumeScene volumeScene{m_volume, m_function, defaultValueDomain(m_volume),
                                      m_scene.worldMatrix(m_volumeNode)};
        const VisibleVolume visible{m_volumeNode, [&](const Ray& worldRay) {
                                        return visibleDistance(volumeScene, m_settings, worldRay,
                                                               0.25f);
                                    }};
        return pick(m_scene, ray, &visible);
    }

    Scene m_scene;
    NodeId m_volumeNode;
    Volume m_volume = ballVolume(200, 0);
    TransferFunction m_function = stepFunction();
    RenderSettings m_settings;
};

TEST_F(VisiblePicking, TheVolumeIsHitAtItsVisibleSurfaceNotAtItsBox) {
    const auto hit = pickVisible(downZ(0, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, m_volumeNode);
    // The box's face is at distance 4.5, the ball's surface at 4.75 (within a voxel, 1/32).
    EXPECT_NEAR(hit->distance, 4.75f, 1.0f / 32.0f);
}

TEST_F(VisiblePicking, APrimitiveInsideTheBoxInFrontOfTheDataWins) {
    const NodeId cube = m_scene.add(NodeKind::Cube, "cube", kNoNode, at({0, 0, 0.4f}, 0.1f));
    EXPECT_EQ(pick(m_scene, downZ(0, 0))->node, m_volumeNode);  // by the box, as before
    const auto hit = pickVisible(downZ(0, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, cube);
    EXPECT_NEAR(hit->distance, 4.55f, 1e-5f);
}

TEST_F(VisiblePicking, TheTransparentPartShowsWhatIsBehindOrNothing) {
    EXPECT_FALSE(pickVisible(downZ(0.45f, 0.45f)));  // the box's corner: clear
    const NodeId behind =
        m_scene.add(NodeKind::Sphere, "behind", kNoNode, at({0.45f, 0.45f, -2.0f}, 0.5f));
    const auto hit = pickVisible(downZ(0.45f, 0.45f));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, behind);
}

TEST_F(VisiblePicking, MipIsHitAtTheLargestValueWhereItsOpacityShows) {
    m_settings.mode = RenderMode::MaximumIntensityProjection;
    const auto hit = pickVisible(downZ(0, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, m_volumeNode);
    EXPECT_GT(hit->distance, 4.75f - 1.0f / 32.0f);  // inside the ball, where the maximum is
    EXPECT_LT(hit->distance, 5.25f + 1.0f / 32.0f);
    EXPECT_FALSE(pickVisible(downZ(0.45f, 0.45f)));  // the maximum there is 0: clear
}

}  // namespace
}  // namespace voxscope::core
