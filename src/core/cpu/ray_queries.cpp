#include "core/cpu/ray_queries.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <optional>
#include <vector>

#include "core/cpu/ray_steps.h"
#include "core/cpu/reference_march.h"

namespace voxscope::core {

using namespace reference;

std::optional<float> visibleDistance(const VolumeScene& scene, const RenderSettings& settings,
                                     const Ray& worldRay, float opacity) {
    VolumeScene plain = scene;
    plain.bricks = nullptr;  // one ray: the occupancy table would cost more than it saves
    const MarchContext context = makeContext(plain, settings);
    const glm::vec3 directionLocal = glm::mat3(context.localFromWorld) * worldRay.direction;
    const float localPerWorld = glm::length(directionLocal);
    const Ray ray{glm::vec3(context.localFromWorld * glm::vec4(worldRay.origin, 1.0f)),
                  directionLocal / localPerWorld};
    glm::vec2 span = intersectBox(ray, context);
    span.x = std::max(span.x, 0.0f);
    const int count = span.x < span.y ? sampleCount(span, context.stepLocal) : 0;
    const auto tOf = [&](int k) { return span.x + (float(k) + 0.5f) * context.stepLocal; };
    if (settings.mode == RenderMode::Isosurface) {
        const std::optional<float> t =
            span.x < span.y ? isoCrossing(context, ray, span, 0.5f) : std::nullopt;
        return t ? std::optional<float>(*t / localPerWorld) : std::nullopt;
    }
    if (settings.mode == RenderMode::MinimumIntensityProjection ||
        settings.mode == RenderMode::AverageIntensityProjection) {
        // One value for the whole ray: visible where its colour is opaque enough, at the box.
        if (count == 0 || marchProjection(context, ray, span, 0.5f).a < opacity) {
            return std::nullopt;
        }
        return span.x / localPerWorld;
    }
    if (settings.mode == RenderMode::MaximumIntensityProjection) {
        // The pixel shows the transfer function of the ray's largest value: visible where
        // that is opaque enough, at the depth of that value.
        float maximum = -1.0f;
        int at = -1;
        for (int k = 0; k < count; ++k) {
            const float value = sampleVolume(context, ray.origin + tOf(k) * ray.direction);
            if (value > maximum) {
                maximum = value;
                at = k;
            }
        }
        if (at < 0 || classify(context, maximum).a < opacity) {
            return std::nullopt;
        }
        return tOf(at) / localPerWorld;
    }
    float accumulated = 0.0f;
    for (int k = 0; k < count; ++k) {
        const float alpha =
            sampleColour(context, ray.origin + tOf(k) * ray.direction, ray.direction).a;
        accumulated += (1.0f - accumulated) * alpha;
        if (accumulated >= opacity) {
            return tOf(k) / localPerWorld;
        }
    }
    return std::nullopt;
}

std::optional<float> halfOpacityValue(const VolumeScene& scene, const RenderSettings& settings,
                                      const Ray& worldRay) {
    VolumeScene plain = scene;
    plain.bricks = nullptr;
    const MarchContext context = makeContext(plain, settings);
    const glm::vec3 directionLocal = glm::mat3(context.localFromWorld) * worldRay.direction;
    const Ray ray{glm::vec3(context.localFromWorld * glm::vec4(worldRay.origin, 1.0f)),
                  glm::normalize(directionLocal)};
    glm::vec2 span = intersectBox(ray, context);
    span.x = std::max(span.x, 0.0f);
    if (!(span.x < span.y)) {
        return std::nullopt;
    }
    const int count = sampleCount(span, context.stepLocal);
    std::vector<float> values(std::size_t(std::max(count, 0)));
    std::vector<float> accumulated(values.size());
    float opacity = 0.0f;
    for (int k = 0; k < count; ++k) {
        const float t = span.x + (float(k) + 0.5f) * context.stepLocal;
        const glm::vec3 local = ray.origin + t * ray.direction;
        values[k] = sampleVolume(context, local);
        const float alpha =
            settings.mode == RenderMode::DirectVolumeRendering
                ? sampleColour(context, local, ray.direction).a
                : correctOpacity(classify(context, values[k]).a, settings.stepVoxels);
        opacity += (1.0f - opacity) * alpha;
        accumulated[k] = opacity;
    }
    if (values.empty()) {
        return std::nullopt;
    }
    if (settings.mode == RenderMode::MaximumIntensityProjection || opacity < kSeenOpacity) {
        return *std::max_element(values.begin(), values.end());
    }
    const auto half = std::lower_bound(accumulated.begin(), accumulated.end(), 0.5f * opacity);
    return values[std::size_t(half - accumulated.begin())];
}

}  // namespace voxscope::core
