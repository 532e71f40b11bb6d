#include "core/scene/scene.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "glm_expect.h"

namespace voxscope::core {
namespace {

using voxscope::test::expectNear;

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

Transform make(glm::vec3 translation, float degreesAboutY, glm::vec3 scale) {
    Transform t;
    t.translation = translation;
    t.rotation = glm::angleAxis(glm::radians(degreesAboutY), glm::vec3(0, 1, 0));
    t.scale = scale;
    return t;
}

TEST(Transform, ScalesThenRotatesThenTranslates) {
    // (1, 0, 0) scaled by 2 is (2, 0, 0); 90 degrees about +y takes +x to -z; then moved by
    // (0, 1, 0): (0, 1, -2).
    const Transform t = make({0, 1, 0}, 90.0f, glm::vec3(2.0f));
    expectNear(apply(t.matrix(), {1, 0, 0}), {0, 1, -2});
}

TEST(Scene, ComposesWorldTransformsDownTheTree) {
    Scene scene;
    const NodeId parent =
        scene.add(NodeKind::Group, "parent", kNoNode, make({10, 0, 0}, 90, glm::vec3(1)));
    const NodeId child =
        scene.add(NodeKind::Cube, "child", parent, make({1, 0, 0}, 0, glm::vec3(3)));
    // The child's origin: (1, 0, 0) rotated by the parent to (0, 0, -1), then moved to (10, 0, -1).
    expectNear(apply(scene.worldMatrix(child), {0, 0, 0}), {10, 0, -1});
    // A point on the child's +x face, (0.5, 0, 0), scaled by 3 to 1.5 along the child's x.
    expectNear(apply(scene.worldMatrix(child), {0.5f, 0, 0}), {10, 0, -2.5f});
    EXPECT_EQ(scene.node(child).parent, parent);
    EXPECT_TRUE(scene.isAncestor(parent, child));
    EXPECT_FALSE(scene.isAncestor(child, parent));
}

TEST(Scene, ReparentKeepsTheWorldTransformAndRefusesCycles) {
    Scene scene;
    const NodeId a = scene.add(NodeKind::Group, "a", kNoNode, make({5, 0, 0}, 30, glm::vec3(2)));
    const NodeId b =
        scene.add(NodeKind::Sphere, "b", kNoNode, make({0, 1, 2}, -45, glm::vec3(0.5f)));
    const glm::mat4 before = scene.worldMatrix(b);
    ASSERT_TRUE(scene.reparent(b, a));
    const glm::mat4 after = scene.worldMatrix(b);
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(after[c][r], before[c][r], 1e-5f);
        }
    }
    EXPECT_EQ(scene.childrenOf(a), std::vector<NodeId>{b});
    EXPECT_EQ(scene.topLevel(), std::vector<NodeId>{a});
    EXPECT_FALSE(scene.reparent(a, b));  // a under its own child
    EXPECT_FALSE(scene.reparent(a, a));
}

TEST(Scene, RemoveTakesTheSubtreeAndIdsAreNotReused) {
    Scene scene;
    const NodeId a = scene.add(NodeKind::Group, "a");
    scene.add(NodeKind::Cube, "a1", a);
    const NodeId b = scene.add(NodeKind::Cone, "b");
    scene.remove(a);
    EXPECT_EQ(scene.size(), 1u);
    EXPECT_EQ(scene.topLevel(), std::vector<NodeId>{b});
    const NodeId c = scene.add(NodeKind::Torus, "c");
    EXPECT_GT(c, b);
}

TEST(Scene, DepthFirstListsParentsBeforeChildrenInOrder) {
    Scene scene;
    const NodeId a = scene.add(NodeKind::Group, "a");
    const NodeId b = scene.add(NodeKind::Group, "b");
    const NodeId a1 = scene.add(NodeKind::Cube, "a1", a);
    const NodeId b1 = scene.add(NodeKind::Cube, "b1", b);
    const NodeId a2 = scene.add(NodeKind::Cube, "a2", a);
    EXPECT_EQ(scene.depthFirst(), (std::vector<NodeId>{a, a1, a2, b, b1}));
    ASSERT_TRUE(scene.reparent(b1, a, 0));
    EXPECT_EQ(scene.depthFirst(), (std::vector<NodeId>{a, b1, a1, a2, b}));
    // Down among its own siblings: "before a2" as the list stands is index 2.
    ASSERT_TRUE(scene.reparent(b1, a, 2));
    EXPECT_EQ(scene.childrenOf(a), (std::vector<NodeId>{a1, b1, a2}));
}

TEST(Scene, DecomposeRecoversTranslationRotationAndScale) {
    Transform t;
    t.translation = {1, -2, 3};
    t.rotation = glm::normalize(glm::quat(0.8f, 0.2f, -0.4f, 0.3f));
    t.scale = {2, 0.5f, 1.5f};
    const Transform back = decompose(t.matrix());
    expectNear(back.translation, t.translation);
    expectNear(back.scale, t.scale);
    // q and -q are the same rotation.
    EXPECT_NEAR(std::abs(glm::dot(back.rotation, t.rotation)), 1.0f, 1e-5f);
}

TEST(Scene, KindNamesRoundTrip) {
    for (const NodeKind kind :
         {NodeKind::Group, NodeKind::Cube, NodeKind::Sphere, NodeKind::Cylinder, NodeKind::Cone,
          NodeKind::Torus, NodeKind::Plane, NodeKind::Volume}) {
        EXPECT_EQ(nodeKindFromName(nodeKindName(kind)), kind);
    }
    EXPECT_EQ(nodeKindFromName("teapot"), std::nullopt);
}

}  // namespace
}  // namespace voxscope::core
