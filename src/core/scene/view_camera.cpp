#include "core/scene/view_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace voxscope::core {

namespace {

constexpr float kMaxElevation = 89.0f;

glm::vec3 lookDirection(ViewKind kind) {
    switch (kind) {
        case ViewKind::Top:
            return {0.0f, -1.0f, 0.0f};
        case ViewKind::Front:
            return {0.0f, 0.0f, -1.0f};
        case ViewKind::Side:
            return {-1.0f, 0.0f, 0.0f};
        case ViewKind::Perspective:
            break;
    }
    return {0.0f, 0.0f, -1.0f};
}

}  // namespace

const char* viewKindName(ViewKind kind) {
    switch (kind) {
        case ViewKind::Perspective:
            return "perspective";
        case ViewKind::Top:
            return "top";
        case ViewKind::Front:
            return "front";
        case ViewKind::Side:
            return "side";
    }
    return "perspective";
}

ViewCamera ViewCamera::standard(ViewKind kind) {
    ViewCamera camera;
    camera.kind = kind;
    // Orthographic eyes stand far back so that nothing in the scene is behind them.
    camera.orbit.distance = kind == ViewKind::Perspective ? 7.0f : 50.0f;
    camera.orbit.orthoHeight = 4.0f;
    camera.orbit.projection =
        kind == ViewKind::Perspective ? Projection::Perspective : Projection::Orthographic;
    return camera;
}

glm::vec3 ViewCamera::eye() const {
    if (kind == ViewKind::Perspective) {
        return orbit.position();
    }
    return orbit.target - orbit.distance * lookDirection(kind);
}

glm::vec3 ViewCamera::up() const {
    return kind == ViewKind::Top ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
}

glm::mat4 ViewCamera::viewMatrix() const { return glm::lookAt(eye(), orbit.target, up()); }

glm::mat4 ViewCamera::projectionMatrix(float aspect) const {
    return orbit.projectionMatrix(aspect);
}

void ViewCamera::orbitBy(float azimuthDeg, float elevationDeg) {
    if (kind != ViewKind::Perspective) {
        return;
    }
    orbit.azimuthDeg = std::fmod(orbit.azimuthDeg + azimuthDeg, 360.0f);
    orbit.elevationDeg =
        std::clamp(orbit.elevationDeg + elevationDeg, -kMaxElevation, kMaxElevation);
}

float ViewCamera::visibleHeight() const {
    if (kind == ViewKind::Perspective) {
        return 2.0f * orbit.distance * std::tan(glm::radians(orbit.fovDeg) / 2.0f);
    }
    return orbit.orthoHeight;
}

void ViewCamera::panByPixels(glm::vec2 pixels, float heightPixels) {
    const float worldPerPixel = visibleHeight() / heightPixels;
    const glm::vec3 forward = glm::normalize(orbit.target - eye());
    const glm::vec3 right = glm::normalize(glm::cross(forward, up()));
    const glm::vec3 screenUp = glm::cross(right, forward);
    // Dragging right moves the scene right, so the target moves left; y grows downwards.
    orbit.target += worldPerPixel * (-pixels.x * right + pixels.y * screenUp);
}

void ViewCamera::zoomBy(float factor) {
    if (kind == ViewKind::Perspective) {
        orbit.distance = std::clamp(orbit.distance / factor, 0.05f, 1000.0f);
    } else {
        orbit.orthoHeight = std::clamp(orbit.orthoHeight / factor, 0.01f, 1000.0f);
    }
}

void ViewCamera::frame(glm::vec3 centre, float radius, float aspect) {
    orbit.target = centre;
    const float r = std::max(radius, 0.01f);
    // A view taller than wide shows less across than up and down.
    const float narrower = std::min(1.0f, std::max(aspect, 0.01f));
    if (kind == ViewKind::Perspective) {
        // The sphere just fits the narrower field of view, with 5% to spare.
        const float halfVertical = glm::radians(orbit.fovDeg) / 2.0f;
        const float halfNarrower = std::atan(narrower * std::tan(halfVertical));
        orbit.distance = 1.05f * r / std::sin(halfNarrower);
    } else {
        orbit.distance = std::max(orbit.distance, 2.0f * r + 1.0f);
        orbit.orthoHeight = 2.1f * r / narrower;
    }
}

}  // namespace voxscope::core
