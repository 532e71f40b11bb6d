#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "core/scene/camera.h"
#include "core/scene/scene.h"

namespace voxscope::core {

/// The primitives' shapes in their local space, all of unit size about the origin:
///   cube [-0.5, 0.5]^3; sphere of radius 0.5; cylinder and cone of radius 0.5 along y from
///   -0.5 to 0.5 (the cone's apex at +0.5); torus about y with radii 0.35 and 0.15; plane the
///   square [-0.5, 0.5]^2 in x and z at y = 0; volume the box [-extent / 2, extent / 2].
/// The unit cube's corners: 0-3 go round the face z = -0.5 through (-,-), (+,-), (+,+), (-,+)
/// in x and y, and 4-7 the same at z = +0.5. The GPU's box triangles and the CPU rasterizer's
/// outline edges index them.
inline constexpr std::array<glm::vec3, 8> kUnitCubeCorners{{{-0.5f, -0.5f, -0.5f},
                                                            {0.5f, -0.5f, -0.5f},
                                                            {0.5f, 0.5f, -0.5f},
                                                            {-0.5f, 0.5f, -0.5f},
                                                            {-0.5f, -0.5f, 0.5f},
                                                            {0.5f, -0.5f, 0.5f},
                                                            {0.5f, 0.5f, 0.5f},
                                                            {-0.5f, 0.5f, 0.5f}}};
inline constexpr float kTorusMajorRadius = 0.35f;
inline constexpr float kTorusMinorRadius = 0.15f;

/// The box a selected node is outlined by, in its local frame about its origin: the shape's
/// own bounds (a volume's box, the torus's flat slab, the plane's square), so that a small
/// curved shape gets 12 clear edges rather than a blob of triangle edges. The plane's box has
/// a hair of thickness, so that its matrix stays invertible.
inline glm::vec3 outlineBox(NodeKind kind, glm::vec3 boxExtent) {
    switch (kind) {
        case NodeKind::Volume:
            return boxExtent;
        case NodeKind::Torus:
            return {1.0f, 2.0f * kTorusMinorRadius, 1.0f};
        case NodeKind::Plane:
            return {1.0f, 1e-4f, 1.0f};
        default:
            return glm::vec3(1.0f);
    }
}

/// The ray parameter t of the first hit with t > 0 along origin + t * direction, where the ray
/// is given in the shape's local space with any direction length (so t stays the world ray's t
/// under the node's affine transform). None for a miss and for Group.
std::optional<float> intersectShape(NodeKind kind, const Ray& localRay, glm::vec3 boxExtent);

/// A triangle mesh with per-vertex normals, counter-clockwise outside.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;
};

/// The mesh of a primitive, matching intersectShape's shape; `segments` around each circle.
/// Empty for Group and Volume (drawn by the ray marcher).
Mesh makeMesh(NodeKind kind, int segments = 48);

}  // namespace voxscope::core
