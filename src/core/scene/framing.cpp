#include "core/scene/framing.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace voxscope::core {

namespace {

// Half the diagonal of the unit cube, rounded up a little: sqrt(3) / 2 = 0.866.
constexpr float kUnitShapeRadius = 0.87f;

}  // namespace

BoundingSphere nodeBounds(const Scene& scene, NodeId id) {
    const glm::mat4 world = scene.worldMatrix(id);
    const float longestAxis =
        std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])),
                  glm::length(glm::vec3(world[2]))});
    return {glm::vec3(world * glm::vec4(0, 0, 0, 1)), kUnitShapeRadius * longestAxis};
}

std::optional<BoundingSphere> sceneBounds(const Scene& scene) {
    if (scene.empty()) {
        return std::nullopt;
    }
    BoundingSphere bounds;
    for (const NodeId id : scene.depthFirst()) {
        bounds.centre += nodeBounds(scene, id).centre / float(scene.size());
    }
    for (const NodeId id : scene.depthFirst()) {
        const BoundingSphere node = nodeBounds(scene, id);
        bounds.radius =
            std::max(bounds.radius, glm::length(node.centre - bounds.centre) + node.radius);
    }
    return bounds;
}

Transform placeNewPrimitive(const Scene& scene) {
    Transform placed;
    const std::optional<BoundingSphere> bounds = sceneBounds(scene);
    if (!bounds) {
        return placed;
    }
    const float scale = 0.4f * bounds->radius;
    // Its own sphere (kUnitShapeRadius * scale) just clear of the scene's, with a tenth to spare.
    const float offset = bounds->radius + 1.1f * kUnitShapeRadius * scale;
    placed.translation = bounds->centre + glm::vec3(offset, 0.0f, 0.0f);
    placed.scale = glm::vec3(scale);
    return placed;
}

}  // namespace voxscope::core
