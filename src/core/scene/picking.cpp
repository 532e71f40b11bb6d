#include "core/scene/picking.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/scene/primitive_shape.h"

namespace voxscope::core {

std::optional<PickHit> pick(const Scene& scene, const Ray& worldRay, const VisibleVolume* volume) {
    std::optional<PickHit> nearest;
    for (const NodeId id : scene.depthFirst()) {
        const SceneNode& node = scene.node(id);
        if (node.kind == NodeKind::Group) {
            continue;
        }
        if (volume && id == volume->node) {
            const std::optional<float> t = volume->visibleDistance(worldRay);
            if (t && (!nearest || *t < nearest->distance)) {
                nearest = PickHit{id, *t};
            }
            continue;
        }
        const glm::mat4 localFromWorld = glm::inverse(scene.worldMatrix(id));
        // The direction is not renormalised, so the ray parameter t is the world distance.
        const Ray localRay{glm::vec3(localFromWorld * glm::vec4(worldRay.origin, 1.0f)),
                           glm::mat3(localFromWorld) * worldRay.direction};
        const auto t = intersectShape(node.kind, localRay, node.boxExtent);
        if (t && (!nearest || *t < nearest->distance)) {
            nearest = PickHit{id, *t};
        }
    }
    return nearest;
}

}  // namespace voxscope::core
