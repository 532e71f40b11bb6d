#pragma once

// The per-ray rules both CPU renderers follow, as shaders/ray_march.glsl does: the sample count,
// opacity correction, compositing and where the opaque scene ends a ray. Written once so the
// fast caster cannot drift from its oracle in them.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "core/base/shader_constants.h"
#include "core/scene/camera.h"
#include "core/volume/volume.h"

namespace voxscope::core {

// The ray's span is cut into round(length / step) segments of one step each, sampled at
// entry + (k + offset) * step: offset 0.5 (the segment centres) without jitter, a per-pixel
// fraction with it. Rounding rather than ceil keeps the sample count exact when the length is a
// whole number of steps give or take float noise, so n steps of opacity a give 1 - (1 - a)^n.
// Both compositing orders visit exactly these samples, so they give the same picture.
inline int sampleCount(glm::vec2 span, float stepLocal) {
    // Truncation is floor from 0 up, and below 0 both give at most 0, which the max makes 0;
    // std::floor is a library call with branches in the baseline x86-64 build.
    return std::max(0, int((span.y - span.x) / stepLocal + 0.5f));
}

// Opacity is defined per voxel of the smallest spacing (contracts section 2).
inline float correctOpacity(float alpha, float stepVoxels) {
    return 1.0f - std::pow(1.0f - alpha, stepVoxels);
}

// Premultiplied accumulation front to back, C += (1 - A) a c, A += (1 - A) a, kept as the
// colour and the transmittance T = 1 - A: C += T a c, T *= 1 - a. The same sums as the GPU's
// (shaders/ray_march.glsl) up to rounding, with one multiplication instead of three operations
// from one sample's T to the next: that chain bounds the fast caster's compositing.
struct FrontToBack {
    glm::vec3 colour{0.0f};
    float transmittance = 1.0f;

    /// Whether the ray may stop: further samples could change the pixel by under 1 %.
    bool opaque() const { return 1.0f - transmittance >= shader::kTerminationAlpha; }
    void add(glm::vec4 sample) {
        const float weight = transmittance * sample.a;
        colour += weight * glm::vec3(sample);
        transmittance *= 1.0f - sample.a;
    }
    /// (C, A).
    glm::vec4 premultiplied() const { return {colour, 1.0f - transmittance}; }
};

// C = C (1 - a) + a c, A = A (1 - a) + a.
inline void compositeBackToFront(glm::vec4& accumulated, glm::vec4 sample) {
    accumulated =
        accumulated * (1.0f - sample.a) + glm::vec4(sample.a * glm::vec3(sample), sample.a);
}

// The isosurface lies between two samples where one is below the iso value and the other is
// not. The crossing is placed between them by linear interpolation of their values: the
// fraction of the step from the first sample.
inline bool crossesIso(float before, float after, float iso) {
    return (before >= iso) != (after >= iso);
}
inline float isoFraction(float before, float after, float iso) {
    return (iso - before) / (after - before);
}
// A brick (BrickGrid: its range covers every value a sample inside it reads) whose values are
// all below the iso value, or all at or above it, holds no crossing between two of its samples.
// Two neighbouring bricks of that kind lie on the same side (their ranges share voxels), so a
// run of them can be leapt over as a whole; only the step into the first of them can cross.
inline bool brickHoldsIso(ValueRange range, float iso) {
    return float(range.min) < iso && float(range.max) >= iso;
}

// The ray parameter, in local units along the local `ray`, where the opaque scene's surface
// lies under pixel (column, row) of a width x height frame whose window depths (OpaqueLayer's)
// are `depths`: the world point at its stored depth, as ray_setup.glsl finds it.
inline float sceneDepthLimit(const glm::mat4& worldFromClip, const glm::mat4& localFromWorld,
                             const Ray& ray, const std::vector<float>& depths, int column, int row,
                             int width, int height) {
    const float depth = depths[std::size_t(row) * std::size_t(width) + std::size_t(column)];
    const glm::vec2 ndc{2.0f * (float(column) + 0.5f) / float(width) - 1.0f,
                        1.0f - 2.0f * (float(row) + 0.5f) / float(height)};
    const glm::vec4 world = worldFromClip * glm::vec4(ndc, 2.0f * depth - 1.0f, 1.0f);
    const glm::vec3 surfaceLocal =
        glm::vec3(localFromWorld * glm::vec4(glm::vec3(world) / world.w, 1.0f));
    return glm::dot(surfaceLocal - ray.origin, ray.direction);
}

}  // namespace voxscope::core
