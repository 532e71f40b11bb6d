#include "core/scene/framing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "core/scene/primitive_shape.h"

namespace voxscope::core {
namespace {

Transform placed(glm::vec3 translation, glm::vec3 scale) {
    Transform transform;
    transform.translation = translation;
    transform.scale = scale;
    return transform;
}

TEST(Framing, AnEmptySceneHasNoBounds) { EXPECT_FALSE(sceneBounds(Scene()).has_value()); }

TEST(Framing, ANodeIsBoundedAboutItsOriginByItsLongestAxis) {
    Scene scene;
    const NodeId cube =
        scene.add(NodeKind::Cube, "cube", kNoNode, placed({1.0f, 2.0f, 3.0f}, {2.0f, 1.0f, 0.5f}));
    const BoundingSphere bounds = nodeBounds(scene, cube);
    EXPECT_FLOAT_EQ(bounds.centre.x, 1.0f);
    EXPECT_FLOAT_EQ(bounds.centre.y, 2.0f);
    EXPECT_FLOAT_EQ(bounds.centre.z, 3.0f);
    EXPECT_FLOAT_EQ(bounds.radius, 0.87f * 2.0f);  // sqrt(3)/2 of the longest side, rounded up
}

TEST(Framing, AChildIsBoundedInTheWorldThroughItsParent) {
    Scene scene;
    const NodeId parent =
        scene.add(NodeKind::Cube, "parent", kNoNode, placed({0.0f, 0.0f, 1.0f}, glm::vec3(3.0f)));
    const NodeId child =
        scene.add(NodeKind::Sphere, "child", parent, placed({1.0f, 0.0f, 0.0f}, glm::vec3(0.5f)));
    const BoundingSphere bounds = nodeBounds(scene, child);
    EXPECT_FLOAT_EQ(bounds.centre.x, 3.0f);  // 1 in the parent's units of 3
    EXPECT_FLOAT_EQ(bounds.centre.z, 1.0f);
    EXPECT_FLOAT_EQ(bounds.radius, 0.87f * 1.5f);
}

TEST(Framing, TheSceneIsCentredOnItsNodesAndReachesTheFarthestEdge) {
    Scene scene;
    scene.add(NodeKind::Sphere, "left", kNoNode, placed({-2.0f, 0.0f, 0.0f}, glm::vec3(1.0f)));
    scene.add(NodeKind::Sphere, "right", kNoNode, placed({4.0f, 0.0f, 0.0f}, glm::vec3(1.0f)));
    const std::optional<BoundingSphere> bounds = sceneBounds(scene);
    ASSERT_TRUE(bounds);
    EXPECT_FLOAT_EQ(bounds->centre.x, 1.0f);
    EXPECT_FLOAT_EQ(bounds->centre.y, 0.0f);
    EXPECT_FLOAT_EQ(bounds->radius, 3.0f + 0.87f);
}

// Whatever the nodes, every corner of every node's unit box lies inside the scene's sphere.
TEST(Framing, EveryNodesBoxLiesInsideTheScenesSphere) {
    Scene scene;
    const NodeId a =
        scene.add(NodeKind::Cube, "a", kNoNode, placed({0.3f, -1.0f, 2.0f}, {1.0f, 2.0f, 0.7f}));
    scene.add(NodeKind::Cylinder, "b", a, placed({1.0f, 1.0f, -1.0f}, {0.2f, 0.4f, 0.2f}));
    scene.add(NodeKind::Volume, "c", kNoNode, placed({-3.0f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.25f}));
    const BoundingSphere bounds = *sceneBounds(scene);
    for (const NodeId id : scene.depthFirst()) {
        const glm::mat4 world = scene.worldMatrix(id);
        for (const glm::vec3& corner : kUnitCubeCorners) {
            const glm::vec3 cornerWorld(world * glm::vec4(corner, 1.0f));
            EXPECT_LE(glm::length(cornerWorld - bounds.centre), bounds.radius + 1e-5f)
                << scene.node(id).name;
        }
    }
}

TEST(Framing, ANewPrimitiveIsAFifthOfTheSceneAndBesideIt) {
    EXPECT_EQ(placeNewPrimitive(Scene()), Transform());  // the unit shape at the origin
    Scene scene;
    scene.add(NodeKind::Volume, "volume");  // the box of longest side 1: radius 0.87
    const Transform placed = placeNewPrimitive(scene);
    const BoundingSphere before = *sceneBounds(scene);
    EXPECT_FLOAT_EQ(placed.scale.x, 0.4f * before.radius);
    const NodeId added = scene.add(NodeKind::Sphere, "sphere", kNoNode, placed);
    const BoundingSphere own = nodeBounds(scene, added);
    EXPECT_GT(glm::length(own.centre - before.centre), before.radius + own.radius)
        << "the new primitive overlaps the scene";
    EXPECT_LT(glm::length(own.centre - before.centre), 1.2f * (before.radius + own.radius));
}

}  // namespace
}  // namespace voxscope::core
