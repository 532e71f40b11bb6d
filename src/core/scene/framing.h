#pragma once

#include <glm/vec3.hpp>
#include <optional>

#include "core/scene/scene.h"

namespace voxscope::core {

/// A sphere in world space, what a camera frames (ViewCamera::frame).
struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

/// Around one node's shape: the unit shapes (and a volume's box, longest side 1) fit in a
/// sphere of radius sqrt(3) / 2 about the node's origin, scaled by the longest axis of its
/// world transform.
BoundingSphere nodeBounds(const Scene& scene, NodeId id);

/// Around the whole scene: centred on the mean of the nodes' centres, reaching the far edge of
/// the farthest node's sphere. nullopt for an empty scene.
std::optional<BoundingSphere> sceneBounds(const Scene& scene);

/// Where a new primitive goes: about a fifth of the scene's size (0.4 x its bounding radius),
/// beside the scene's sphere on +X so that it is neither hidden inside a volume nor hides it;
/// the unit shape at the origin in an empty scene.
Transform placeNewPrimitive(const Scene& scene);

}  // namespace voxscope::core
