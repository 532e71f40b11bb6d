#include "core/scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace voxscope::core {

glm::mat4 Transform::matrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
}

}  // namespace voxscope::core
