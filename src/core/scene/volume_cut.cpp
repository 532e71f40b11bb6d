#include "core/scene/volume_cut.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

namespace voxscope::core {

bool CropBox::isValid() const {
    for (int axis = 0; axis < 3; ++axis) {
        if (!(0.0f <= low[axis] && low[axis] < high[axis] && high[axis] <= 1.0f)) {
            return false;
        }
    }
    return true;
}

LocalBox croppedBox(glm::vec3 extent, const CropBox& crop) {
    return {(crop.low - 0.5f) * extent, (crop.high - 0.5f) * extent};
}

glm::vec2 cutSpan(const Ray& ray, glm::vec3 extent, const CropBox& crop, const ClipPlane& clip) {
    const LocalBox box = croppedBox(extent, crop);
    glm::vec2 span = intersectSlabs(ray, box.low, box.high);
    if (!clip.enabled) {
        return span;
    }
    // normal . (origin + t direction) >= distance
    const float along = glm::dot(clip.normal, ray.direction);
    const float margin = glm::dot(clip.normal, ray.origin) - clip.distance;
    if (along > 0.0f) {
        span.x = std::max(span.x, -margin / along);
    } else if (along < 0.0f) {
        span.y = std::min(span.y, -margin / along);
    } else if (margin < 0.0f) {
        span.y = -std::numeric_limits<float>::infinity();  // parallel, on the cut side
    }
    return span;
}

}  // namespace voxscope::core
