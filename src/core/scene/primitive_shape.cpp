#include "core/scene/primitive_shape.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace voxscope::core {

namespace {

constexpr float kHalf = 0.5f;
constexpr float kConeSlope = 0.5f;  // radius lost per unit of height: r(y) = k (0.5 - y)

// The smallest root t > 0 of a t^2 + b t + c = 0 that passes `accept`, if any.
template <class Accept>
std::optional<float> smallestPositiveRoot(float a, float b, float c, Accept accept) {
    if (std::abs(a) < 1e-12f) {
        return std::nullopt;
    }
    const float discriminant = b * b - 4.0f * a * c;
    if (discriminant < 0.0f) {
        return std::nullopt;
    }
    const float root = std::sqrt(discriminant);
    float t0 = (-b - root) / (2.0f * a), t1 = (-b + root) / (2.0f * a);
    if (t0 > t1) {
        std::swap(t0, t1);
    }
    for (const float t : {t0, t1}) {
        if (t > 0.0f && accept(t)) {
            return t;
        }
    }
    return std::nullopt;
}

std::optional<float> nearest(std::optional<float> a, std::optional<float> b) {
    if (a && b) {
        return std::min(*a, *b);
    }
    return a ? a : b;
}

std::optional<float> intersectBox(const Ray& ray, glm::vec3 halfSize) {
    const glm::vec2 span = intersectSlabs(ray, -halfSize, halfSize);
    const float entry = span.x, exit = span.y;
    if (!(entry <= exit) || exit <= 0.0f) {
        return std::nullopt;
    }
    return entry > 0.0f ? entry : exit;
}

glm::vec3 at(const Ray& ray, float t) { return ray.origin + t * ray.direction; }

// The disc y = height, x^2 + z^2 <= radius^2.
std::optional<float> intersectDisc(const Ray& ray, float height, float radius) {
    if (ray.direction.y == 0.0f) {
        return std::nullopt;
    }
    const float t = (height - ray.origin.y) / ray.direction.y;
    const glm::vec3 p = at(ray, t);
    return t > 0.0f && p.x * p.x + p.z * p.z <= radius * radius ? std::optional(t) : std::nullopt;
}

std::optional<float> intersectSphere(const Ray& ray) {
    const glm::vec3 o = ray.origin, d = ray.direction;
    return smallestPositiveRoot(glm::dot(d, d), 2.0f * glm::dot(o, d),
                                glm::dot(o, o) - kHalf * kHalf, [](float) { return true; });
}

std::optional<float> intersectCylinder(const Ray& ray) {
    const glm::vec3 o = ray.origin, d = ray.direction;
    const auto side = smallestPositiveRoot(d.x * d.x + d.z * d.z, 2.0f * (o.x * d.x + o.z * d.z),
                                           o.x * o.x + o.z * o.z - kHalf * kHalf, [&](float t) {
                                               return std::abs(at(ray, t).y) <= kHalf;
                                           });
    return nearest(side,
                   nearest(intersectDisc(ray, kHalf, kHalf), intersectDisc(ray, -kHalf, kHalf)));
}

std::optional<float> intersectCone(const Ray& ray) {
    const glm::vec3 o = ray.origin, d = ray.direction;
    const float k2 = kConeSlope * kConeSlope, h = kHalf - o.y;
    const auto side = smallestPositiveRoot(
        d.x * d.x + d.z * d.z - k2 * d.y * d.y, 2.0f * (o.x * d.x + o.z * d.z + k2 * h * d.y),
        o.x * o.x + o.z * o.z - k2 * h * h,
        [&](float t) { return std::abs(at(ray, t).y) <= kHalf; });
    return nearest(side, intersectDisc(ray, -kHalf, kHalf));
}

float torusDistance(glm::vec3 p) {
    const float ring = std::sqrt(p.x * p.x + p.z * p.z) - kTorusMajorRadius;
    return std::sqrt(ring * ring + p.y * p.y) - kTorusMinorRadius;
}

// Sphere tracing of the torus's distance field from where the ray enters its bounding box; the
// field is exact, so each step is safe.
std::optional<float> intersectTorus(const Ray& ray) {
    const float length = glm::length(ray.direction);
    const Ray unit{ray.origin, ray.direction / length};
    const glm::vec3 bound{kHalf, kTorusMinorRadius, kHalf};
    const glm::vec2 span = intersectSlabs(unit, -bound, bound);
    float t = std::max(span.x, 0.0f);
    const float exit = span.y;
    for (int step = 0; step < 256 && t <= exit; ++step) {
        const float distance = torusDistance(at(unit, t));
        if (distance < 1e-5f) {
            return t / length;
        }
        t += distance;
    }
    return std::nullopt;
}

std::optional<float> intersectPlane(const Ray& ray) {
    if (ray.direction.y == 0.0f) {
        return std::nullopt;
    }
    const float t = -ray.origin.y / ray.direction.y;
    const glm::vec3 p = at(ray, t);
    return t > 0.0f && std::abs(p.x) <= kHalf && std::abs(p.z) <= kHalf ? std::optional(t)
                                                                        : std::nullopt;
}

}  // namespace

std::optional<float> intersectShape(NodeKind kind, const Ray& localRay, glm::vec3 boxExtent) {
    switch (kind) {
        case NodeKind::Cube:
            return intersectBox(localRay, glm::vec3(kHalf));
        case NodeKind::Volume:
            return intersectBox(localRay, 0.5f * boxExtent);
        case NodeKind::Sphere:
            return intersectSphere(localRay);
        case NodeKind::Cylinder:
            return intersectCylinder(localRay);
        case NodeKind::Cone:
            return intersectCone(localRay);
        case NodeKind::Torus:
            return intersectTorus(localRay);
        case NodeKind::Plane:
            return intersectPlane(localRay);
        case NodeKind::Group:
            break;
    }
    return std::nullopt;
}

}  // namespace voxscope::core
