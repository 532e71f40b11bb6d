#pragma once

#include <optional>

#include "core/scene/camera.h"
#include "core/scene/scene.h"

namespace voxscope::core {

struct PickHit {
    NodeId node = kNoNode;
    float distance = 0.0f;  // along the world ray, in world units
};

/// The front-most node whose shape (primitive_shape.h) the world ray hits, by CPU ray casting
/// in each node's own local frame; none where the ray hits nothing. worldRay.direction must
/// have unit length.
std::optional<PickHit> pick(const Scene& scene, const Ray& worldRay);

}  // namespace voxscope::core
