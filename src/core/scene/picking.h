#pragma once

#include <functional>
#include <optional>

#include "core/scene/camera.h"
#include "core/scene/scene.h"

namespace voxscope::core {

struct PickHit {
    NodeId node = kNoNode;
    float distance = 0.0f;  // along the world ray, in world units
};

/// The volume node that shows data, and where a world ray first sees it (its first visible
/// sample, core::visibleDistance, as a world distance; nullopt where the ray sees through).
struct VisibleVolume {
    NodeId node = kNoNode;
    std::function<std::optional<float>(const Ray& worldRay)> visibleDistance;
};

/// The front-most node whose shape (primitive_shape.h) the world ray hits, by CPU ray casting
/// in each node's own local frame; none where the ray hits nothing. worldRay.direction must
/// have unit length. With `volume`, that node is hit where it is visible, not at its box: a
/// primitive inside the box in front of the visible data wins, and a ray through the
/// transparent part of the volume picks what lies behind.
std::optional<PickHit> pick(const Scene& scene, const Ray& worldRay,
                            const VisibleVolume* volume = nullptr);

}  // namespace voxscope::core
