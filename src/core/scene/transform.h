#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace voxscope::core {

/// A node's placement relative to its parent: scale, then rotate, then translate.
struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
    glm::vec3 scale{1.0f};

    /// parentFromLocal = T * R * S.
    glm::mat4 matrix() const;
    bool operator==(const Transform&) const = default;
};

}  // namespace voxscope::core
