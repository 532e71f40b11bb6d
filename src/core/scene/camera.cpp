#include "core/scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace voxscope::core {

namespace {

// Clip planes: near small enough for a camera inside the unit box, far well past the scene.
constexpr float kNearPlane = 0.01f;
constexpr float kFarPlaneBeyondTarget = 10.0f;

}  // namespace

glm::vec3 OrbitCamera::position() const {
    const float az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
    const glm::vec3 offset{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
    return target + distance * offset;
}

glm::mat4 OrbitCamera::viewMatrix() const {
    return glm::lookAt(position(), target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projectionMatrix(float aspect) const {
    const float far = distance + kFarPlaneBeyondTarget;
    if (projection == Projection::Perspective) {
        return glm::perspective(glm::radians(fovDeg), aspect, kNearPlane, far);
    }
    const float halfHeight = orthoHeight / 2.0f, halfWidth = halfHeight * aspect;
    return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, kNearPlane, far);
}

Ray rayThroughPixel(const glm::mat4& worldFromClip, int column, int row, int width, int height) {
    return rayThroughPoint(worldFromClip, {float(column) + 0.5f, float(row) + 0.5f},
                           {float(width), float(height)});
}

Ray rayThroughPoint(const glm::mat4& worldFromClip, glm::vec2 point, glm::vec2 size) {
    const float x = 2.0f * point.x / size.x - 1.0f;
    const float y = 1.0f - 2.0f * point.y / size.y;
    const glm::vec4 nearPoint = worldFromClip * glm::vec4(x, y, -1.0f, 1.0f);
    const glm::vec4 farPoint = worldFromClip * glm::vec4(x, y, 1.0f, 1.0f);
    const glm::vec3 origin = glm::vec3(nearPoint) / nearPoint.w;
    const glm::vec3 end = glm::vec3(farPoint) / farPoint.w;
    return {origin, glm::normalize(end - origin)};
}

}  // namespace voxscope::core
