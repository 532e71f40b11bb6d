#include "core/scene/picking.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/primitive_shape.h"

namespace voxscope::core {
namespace {

// A ray along -z from z = 5 through (x, y).
Ray downZ(float x, float y) { return {{x, y, 5.0f}, {0.0f, 0.0f, -1.0f}}; }

TEST(PrimitiveShape, EachShapeIsHitWhereItsSurfaceIs) {
    const glm::vec3 unit(1.0f);
    // Along the axis from z = 5, every shape but the plane and the torus first meets z = 0.5.
    for (const NodeKind kind : {NodeKind::Cube, NodeKind::Sphere, NodeKind::Volume}) {
        const auto t = intersectShape(kind, downZ(0, 0), unit);
        ASSERT_TRUE(t) << nodeKindName(kind);
        EXPECT_NEAR(*t, 4.5f, 1e-5f) << nodeKindName(kind);
    }
    // The cylinder's and cone's axis is y: from the side, the cylinder's wall is at z = 0.5;
    // the cone at height y = 0 has radius 0.25.
    EXPECT_NEAR(*intersectShape(NodeKind::Cylinder, downZ(0, 0), unit), 4.5f, 1e-5f);
    EXPECT_NEAR(*intersectShape(NodeKind::Cone, downZ(0, 0), unit), 4.75f, 1e-5f);
    // The torus lies in the xz plane, so the ray along z meets its outer rim at z = 0.5.
    EXPECT_NEAR(*intersectShape(NodeKind::Torus, downZ(0, 0), unit), 4.5f, 1e-4f);
    // Seen from above (along -y), its hole lets the axis ray through, and a ray through the
    // tube's centre line at x = 0.35 meets the tube's top at y = 0.15.
    const Ray holeRay{{0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
    const Ray tubeRay{{kTorusMajorRadius, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
    EXPECT_FALSE(intersectShape(NodeKind::Torus, holeRay, unit));
    EXPECT_NEAR(*intersectShape(NodeKind::Torus, tubeRay, unit), 4.85f, 1e-4f);
    // The plane lies in y = 0, so test it from above.
    const Ray downY{{0.2f, 3.0f, 0.1f}, {0.0f, -1.0f, 0.0f}};
    EXPECT_NEAR(*intersectShape(NodeKind::Plane, downY, unit), 3.0f, 1e-5f);
    EXPECT_FALSE(intersectShape(NodeKind::Plane, downZ(0, 0), unit));  // edge-on
    EXPECT_FALSE(intersectShape(NodeKind::Group, downZ(0, 0), unit));
}

TEST(PrimitiveShape, MissesOutsideAndHitsFromInside) {
    EXPECT_FALSE(intersectShape(NodeKind::Sphere, downZ(0.51f, 0), glm::vec3(1)));
    EXPECT_FALSE(intersectShape(NodeKind::Cube, downZ(0.6f, 0.0f), glm::vec3(1)));
    // The cone narrows: at y = 0.4 its radius is 0.05, so x = 0.1 misses there.
    EXPECT_FALSE(intersectShape(NodeKind::Cone, downZ(0.1f, 0.4f), glm::vec3(1)));
    // From the centre the sphere is hit at its far side, 0.5 away.
    const Ray fromCentre{{0, 0, 0}, {1, 0, 0}};
    EXPECT_NEAR(*intersectShape(NodeKind::Sphere, fromCentre, glm::vec3(1)), 0.5f, 1e-5f);
    // A volume box of extent (1, 0.5, 0.25) is hit at z = 0.125.
    EXPECT_NEAR(*intersectShape(NodeKind::Volume, downZ(0, 0), {1.0f, 0.5f, 0.25f}), 4.875f, 1e-5f);
}

TEST(PrimitiveShape, CapsOfCylinderAndCone) {
    const Ray downY{{0.1f, 3.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
    EXPECT_NEAR(*intersectShape(NodeKind::Cylinder, downY, glm::vec3(1)), 2.5f, 1e-5f);
    // From above, the cone's side at radius 0.1 is at y = 0.5 - 0.1 / 0.5 = 0.3.
    EXPECT_NEAR(*intersectShape(NodeKind::Cone, downY, glm::vec3(1)), 2.7f, 1e-5f);
    const Ray upY{{0.1f, -3.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    EXPECT_NEAR(*intersectShape(NodeKind::Cone, upY, glm::vec3(1)), 2.5f, 1e-5f);  // the base
}

TEST(Mesh, TrianglesWindOutwardsAndNormalsHaveUnitLength) {
    for (const NodeKind kind : {NodeKind::Cube, NodeKind::Sphere, NodeKind::Cylinder,
                                NodeKind::Cone, NodeKind::Torus, NodeKind::Plane}) {
        const Mesh mesh = makeMesh(kind, 24);
        ASSERT_FALSE(mesh.indices.empty()) << nodeKindName(kind);
        ASSERT_EQ(mesh.indices.size() % 3, 0u);
        for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
            const glm::vec3 a = mesh.positions[mesh.indices[i]];
            const glm::vec3 b = mesh.positions[mesh.indices[i + 1]];
            const glm::vec3 c = mesh.positions[mesh.indices[i + 2]];
            const glm::vec3 face = glm::cross(b - a, c - a);
            ASSERT_GT(glm::length(face), 1e-7f) << nodeKindName(kind) << " degenerate " << i / 3;
            const glm::vec3 vertexNormals = mesh.normals[mesh.indices[i]] +
                                            mesh.normals[mesh.indices[i + 1]] +
                                            mesh.normals[mesh.indices[i + 2]];
            ASSERT_GT(glm::dot(face, vertexNormals), 0.0f)
                << nodeKindName(kind) << " triangle " << i / 3;
        }
        for (const glm::vec3& n : mesh.normals) {
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
        }
    }
}

TEST(Mesh, VerticesLieOnTheShapesThatPickingUses) {
    // Every sphere vertex is 0.5 from the centre; every torus vertex 0.15 from its ring.
    for (const glm::vec3& p : makeMesh(NodeKind::Sphere, 24).positions) {
        ASSERT_NEAR(glm::length(p), 0.5f, 1e-5f);
    }
    for (const glm::vec3& p : makeMesh(NodeKind::Torus, 24).positions) {
        const float ring = std::sqrt(p.x * p.x + p.z * p.z) - kTorusMajorRadius;
        ASSERT_NEAR(std::sqrt(ring * ring + p.y * p.y), kTorusMinorRadius, 1e-5f);
    }
}

TEST(Picking, TheFrontMostNodeWinsInEachNodesOwnFrame) {
    Scene scene;
    Transform near;
    near.translation = {0, 0, 1};
    Transform far;
    far.translation = {0, 0, -1};
    far.scale = glm::vec3(3.0f);
    const NodeId front = scene.add(NodeKind::Sphere, "front", kNoNode, near);
    const NodeId back = scene.add(NodeKind::Cube, "back", kNoNode, far);
    // Through the centre: the sphere at z = 1.5 comes first, 3.5 from the eye at z = 5.
    const auto hit = pick(scene, downZ(0, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, front);
    EXPECT_NEAR(hit->distance, 3.5f, 1e-5f);
    // Beside the sphere only the big cube (half-size 1.5, front face z = 0.5).
    const auto side = pick(scene, downZ(1.0f, 0));
    ASSERT_TRUE(side);
    EXPECT_EQ(side->node, back);
    EXPECT_NEAR(side->distance, 4.5f, 1e-5f);
    EXPECT_FALSE(pick(scene, downZ(2.0f, 0)));  // empty space
}

TEST(Picking, NestedAndRotatedNodes) {
    Scene scene;
    Transform turned;
    turned.translation = {3, 0, 0};
    turned.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    const NodeId group = scene.add(NodeKind::Group, "group", kNoNode, turned);
    Transform offset;
    offset.translation = {1, 0, 0};  // along the group's x, which the rotation turns to world +y
    const NodeId cylinder = scene.add(NodeKind::Cylinder, "cylinder", group, offset);
    // The cylinder sits at world (3, 1, 0) with its axis along world -x: seen along -z it
    // covers x in [2.5, 3.5], y in [0.5, 1.5].
    const auto hit = pick(scene, downZ(3.4f, 1.4f));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, cylinder);
    EXPECT_FALSE(pick(scene, downZ(3.0f, 0.0f)));
    EXPECT_FALSE(pick(scene, downZ(3.6f, 1.0f)));
}

}  // namespace
}  // namespace voxscope::core
