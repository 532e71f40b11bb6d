#pragma once

#include <algorithm>
#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace voxscope::core {

enum class Projection { Perspective, Orthographic };

/// A camera orbiting a target (contracts section 1): it sits at
/// target + distance * (sin(az) cos(el), sin(el), cos(az) cos(el)) and looks at the target with
/// +Y up. Lengths are in world units, where a volume node's longest side is 1.
struct OrbitCamera {
    float azimuthDeg = 30.0f;
    float elevationDeg = 20.0f;
    float distance = 3.2f;
    float fovDeg = 30.0f;      // vertical field of view, perspective only
    float orthoHeight = 1.5f;  // visible height, orthographic only
    Projection projection = Projection::Perspective;
    glm::vec3 target{0.0f};

    glm::vec3 position() const;
    glm::mat4 viewMatrix() const;
    /// OpenGL clip space (depth -1..1). The near plane is close enough that a camera inside a
    /// volume still sees what lies in front of it.
    glm::mat4 projectionMatrix(float aspect) const;
};

/// A ray in some space; direction has unit length in that space.
struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;
};

/// Slab test of a ray against the axis-aligned box [low, high]: the ray parameters where it
/// enters and leaves (entry > exit when it misses; either may be negative).
/// Inline: every ray of every CPU frame calls it, across translation units.
inline glm::vec2 intersectSlabs(const Ray& ray, glm::vec3 low, glm::vec3 high) {
    const glm::vec3 inverse = 1.0f / ray.direction;
    const glm::vec3 t0 = (low - ray.origin) * inverse;
    const glm::vec3 t1 = (high - ray.origin) * inverse;
    const glm::vec3 tNear = glm::min(t0, t1), tFar = glm::max(t0, t1);
    return {std::max({tNear.x, tNear.y, tNear.z}), std::min({tFar.x, tFar.y, tFar.z})};
}

/// The ray through the centre of pixel (column, row) of a width x height image, row 0 at the top,
/// made by unprojecting the pixel's points on the near and far planes with worldFromClip (the
/// inverse of projection * view): so the same code serves perspective and orthographic cameras.
/// The origin lies on the near plane.
Ray rayThroughPixel(const glm::mat4& worldFromClip, int column, int row, int width, int height);

/// The same for a point anywhere in the image: `point` in pixels from the top-left corner of
/// an image of `size` pixels (a mouse position; pixel centres are at .5).
Ray rayThroughPoint(const glm::mat4& worldFromClip, glm::vec2 point, glm::vec2 size);

}  // namespace voxscope::core
