#include "core/cpu/cpu_ray_marcher.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "core/base/shader_constants.h"
#include "core/cpu/ray_steps.h"
#include "core/cpu/reference_march.h"
#include "core/transfer/brick_occupancy.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/volume_geometry.h"

namespace voxscope::core {

namespace reference {

using shader::kMinGradientLength;

MarchContext makeContext(const VolumeScene& scene, const RenderSettings& settings) {
    const VolumeGeometry geometry(scene.volume);
    MarchContext context{scene.volume,
                         scene.transferFunction,
                         scene.domain,
                         settings,
                         geometry,
                         settings.stepVoxels * geometry.voxelLocal,
                         glm::inverse(scene.worldFromLocal),
                         scene.bricks,
                         {},
                         readsPrecomputedGradients(settings) ? scene.gradients : nullptr,
                         isoStoredValue(settings, scene.volume),
                         appliesGradientOpacity(settings),
                         0.0f};
    if (context.gradientOpacity) {
        context.gradientOpacityEntries = gradientOpacityEntriesPerRendererGradient(
            settings.gradientOpacity, dataGradientPerRendererGradient(scene.volume, scene.domain));
    }
    if (scene.bricks) {
        context.occupied = brickOccupancy(*scene.bricks, scene.transferFunction, scene.domain);
    }
    return context;
}

// The brick holding a local position (BrickGrid: brick b spans texture coordinates
// [8b / X, (8b + 8) / X)), clamped to the grid.
glm::ivec3 brickAt(const MarchContext& context, glm::vec3 local) {
    const glm::vec3 texel = local / context.geometry.extent + 0.5f;
    const glm::ivec3 brick(
        glm::floor(texel * context.geometry.dims / float(BrickGrid::kBrickSize)));
    return glm::clamp(brick, glm::ivec3(0), context.bricks->brickCount() - 1);
}

// The brick's box in local space.
std::pair<glm::vec3, glm::vec3> brickBox(const MarchContext& context, glm::ivec3 brick) {
    const glm::vec3 size(BrickGrid::kBrickSize);
    const glm::vec3 low =
        (glm::vec3(brick) * size / context.geometry.dims - 0.5f) * context.geometry.extent;
    const glm::vec3 high =
        (glm::vec3(brick + 1) * size / context.geometry.dims - 0.5f) * context.geometry.extent;
    return {low, high};
}

// Where the ray leaves the brick going forwards (exit) or backwards (entry).
float brickExit(const MarchContext& context, const Ray& ray, glm::ivec3 brick) {
    const auto [low, high] = brickBox(context, brick);
    const glm::vec3 t =
        (glm::mix(low, high, glm::step(0.0f, ray.direction)) - ray.origin) / ray.direction;
    return std::min({t.x, t.y, t.z});
}

float brickEntry(const MarchContext& context, const Ray& ray, glm::ivec3 brick) {
    const auto [low, high] = brickBox(context, brick);
    const glm::vec3 t =
        (glm::mix(high, low, glm::step(0.0f, ray.direction)) - ray.origin) / ray.direction;
    return std::max({t.x, t.y, t.z});
}

// The ray against the box [-extent / 2, extent / 2], cropped and clipped: where it enters and
// leaves what is rendered.
glm::vec2 intersectBox(const Ray& ray, const MarchContext& context) {
    return cutSpan(ray, context.geometry.extent, context.settings.crop, context.settings.clip);
}

// The raw voxel value at a voxel coordinate (voxel i's centre at i), trilinear with clamping at
// the borders: what a GL_LINEAR, GL_CLAMP_TO_EDGE 3D texture returns.
float sampleVoxel(const Volume& volume, glm::vec3 voxel) {
    const glm::ivec3 last = volume.dims() - 1;
    const glm::vec3 base = glm::floor(voxel);
    const glm::vec3 f = voxel - base;
    const glm::ivec3 i0 = glm::clamp(glm::ivec3(base), glm::ivec3(0), last);
    const glm::ivec3 i1 = glm::clamp(glm::ivec3(base) + 1, glm::ivec3(0), last);
    const auto v = [&](int x, int y, int z) { return float(volume.at(x, y, z)); };
    const float x00 = std::lerp(v(i0.x, i0.y, i0.z), v(i1.x, i0.y, i0.z), f.x);
    const float x10 = std::lerp(v(i0.x, i1.y, i0.z), v(i1.x, i1.y, i0.z), f.x);
    const float x01 = std::lerp(v(i0.x, i0.y, i1.z), v(i1.x, i0.y, i1.z), f.x);
    const float x11 = std::lerp(v(i0.x, i1.y, i1.z), v(i1.x, i1.y, i1.z), f.x);
    return std::lerp(std::lerp(x00, x10, f.y), std::lerp(x01, x11, f.y), f.z);
}

// Local position to voxel coordinate: texture coordinate local / extent + 0.5 spans whole
// voxels, so voxel i's centre (texture (i + 0.5) / X) lands on i.
glm::vec3 voxelFromLocal(const MarchContext& context, glm::vec3 local) {
    return (local / context.geometry.extent + 0.5f) * context.geometry.dims - 0.5f;
}

float sampleVolume(const MarchContext& context, glm::vec3 local) {
    return sampleVoxel(context.volume, voxelFromLocal(context, local));
}

glm::vec4 classify(const MarchContext& context, float value) {
    return context.transferFunction.classify(value, context.domain);
}

// Central differences with h voxels per axis, per unit of the smallest spacing, in fractions of
// the value domain: the gradient's direction respects the spacing, its length is comparable
// with kMinGradientLength.
glm::vec3 gradientAt(const MarchContext& context, glm::vec3 local) {
    const glm::vec3 voxel = voxelFromLocal(context, local);
    if (context.gradients) {
        return decodeGradient(context.gradients->sample(voxel)) * context.gradients->valueRange() /
               (context.domain.high - context.domain.low);
    }
    const float h = context.settings.gradientStepVoxels;
    glm::vec3 gradient;
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 offset(0.0f);
        offset[axis] = h;
        const float difference = sampleVoxel(context.volume, voxel + offset) -
                                 sampleVoxel(context.volume, voxel - offset);
        gradient[axis] = difference / (2.0f * h * context.geometry.spacingInMinSpacings[axis]);
    }
    return gradient / (context.domain.high - context.domain.low);
}

// Phong with a white headlight: the light comes from the eye, along -rayDirection. Two-sided,
// so a boundary is lit whichever way its gradient points.
glm::vec3 shade(const PhongMaterial& phong, glm::vec3 colour, glm::vec3 gradient,
                glm::vec3 rayDirection) {
    const float length = glm::length(gradient);
    if (length < kMinGradientLength) {
        return colour;  // no surface direction here: unshaded
    }
    const glm::vec3 toLight = -rayDirection;
    const float cosine = std::abs(glm::dot(gradient / length, toLight));
    // With the light at the eye, the reflected light meets the eye at cos = 2 cos^2 - 1.
    const float highlight =
        std::pow(std::max(2.0f * cosine * cosine - 1.0f, 0.0f), phong.shininess);
    const glm::vec3 lit =
        colour * (phong.ambient + phong.diffuse * cosine) + glm::vec3(phong.specular * highlight);
    return glm::min(lit, glm::vec3(1.0f));
}

// The gradient-opacity factor of a gradient (gradientAt's units): the table, linear between
// entries, at the position its length stands for.
float gradientOpacityFactor(const MarchContext& context, glm::vec3 gradient) {
    return context.settings.gradientOpacity.factorAtEntry(glm::length(gradient) *
                                                          context.gradientOpacityEntries);
}

// The sample's colour (shaded if asked) and step-corrected opacity. Gradient opacity scales
// the per-voxel opacity before the step correction, so the step changes noise, not the picture.
glm::vec4 sampleColour(const MarchContext& context, glm::vec3 local, glm::vec3 direction) {
    glm::vec4 rgba = classify(context, sampleVolume(context, local));
    glm::vec3 gradient(0.0f);
    if (context.gradientOpacity && rgba.a > 0.0f) {
        gradient = gradientAt(context, local);
        rgba.a *= gradientOpacityFactor(context, gradient);
    }
    const float alpha = correctOpacity(rgba.a, context.settings.stepVoxels);
    if (alpha <= 0.0f) {
        return glm::vec4(0.0f);
    }
    glm::vec3 colour(rgba);
    if (context.settings.shading) {
        if (!context.gradientOpacity) {
            gradient = gradientAt(context, local);
        }
        colour = shade(context.settings.phong, colour, gradient, direction);
    }
    return {colour, alpha};
}

// The sample index of the first sample at or after ray parameter t.
int firstSampleFrom(float t, glm::vec2 span, float stepLocal, float offset) {
    return int(std::ceil((t - span.x) / stepLocal - offset));
}

bool emptyBrick(const MarchContext& context, glm::ivec3 brick) {
    return context.occupied[context.bricks->index(brick)] == 0;
}

// Skipped samples lie inside a brick the transfer function makes transparent: their opacity
// is 0, so neither compositing order would have changed by them.
glm::vec4 marchDvr(const MarchContext& context, const Ray& ray, glm::vec2 span, float offset) {
    const int count = sampleCount(span, context.stepLocal);
    const auto tOf = [&](int k) { return span.x + (float(k) + offset) * context.stepLocal; };
    if (context.settings.compositing == Compositing::FrontToBack) {
        FrontToBack accumulated;
        for (int k = 0; k < count && !accumulated.opaque();) {
            const glm::vec3 local = ray.origin + tOf(k) * ray.direction;
            if (context.bricks) {
                const glm::ivec3 brick = brickAt(context, local);
                if (emptyBrick(context, brick)) {
                    const float exit = brickExit(context, ray, brick);
                    k = std::max(k + 1, firstSampleFrom(exit, span, context.stepLocal, offset));
                    continue;
                }
            }
            accumulated.add(sampleColour(context, local, ray.direction));
            ++k;
        }
        return accumulated.premultiplied();
    }
    glm::vec4 accumulated(0.0f);
    for (int k = count - 1; k >= 0;) {
        const glm::vec3 local = ray.origin + tOf(k) * ray.direction;
        if (context.bricks) {
            const glm::ivec3 brick = brickAt(context, local);
            if (emptyBrick(context, brick)) {
                const float entry = brickEntry(context, ray, brick);
                k = std::min(k - 1, firstSampleFrom(entry, span, context.stepLocal, offset) - 1);
                continue;
            }
        }
        compositeBackToFront(accumulated, sampleColour(context, local, ray.direction));
        --k;
    }
    return accumulated;
}

// The largest value along the ray, then its transfer-function colour, premultiplied.
glm::vec4 marchMip(const MarchContext& context, const Ray& ray, glm::vec2 span, float offset) {
    const int count = sampleCount(span, context.stepLocal);
    if (count == 0) {
        return glm::vec4(0.0f);
    }
    float maximum = -1.0f;
    for (int k = 0; k < count;) {
        const float t = span.x + (float(k) + offset) * context.stepLocal;
        const glm::vec3 local = ray.origin + t * ray.direction;
        // A brick whose largest value does not beat the maximum so far cannot change it.
        if (context.bricks &&
            float(context.bricks->range(brickAt(context, local)).max) <= maximum) {
            const float exit = brickExit(context, ray, brickAt(context, local));
            k = std::max(k + 1, firstSampleFrom(exit, span, context.stepLocal, offset));
            continue;
        }
        maximum = std::max(maximum, sampleVolume(context, local));
        ++k;
    }
    const glm::vec4 rgba = classify(context, maximum);
    return {glm::vec3(rgba) * rgba.a, rgba.a};
}

float projectedValue(const MarchContext& context, const Ray& ray, glm::vec2 span, float offset) {
    const int count = sampleCount(span, context.stepLocal);
    const RenderMode mode = context.settings.mode;
    float minimum = 1e30f, maximum = -1e30f, sum = 0.0f;
    for (int k = 0; k < count; ++k) {
        const float t = span.x + (float(k) + offset) * context.stepLocal;
        const float value = sampleVolume(context, ray.origin + t * ray.direction);
        minimum = std::min(minimum, value);
        maximum = std::max(maximum, value);
        sum += value;
    }
    if (mode == RenderMode::MinimumIntensityProjection) {
        return minimum;
    }
    return mode == RenderMode::MaximumIntensityProjection ? maximum : sum / float(count);
}

// The smallest value along the ray (every sample read), or the mean of the samples, then its
// transfer-function colour, premultiplied: minimum and average intensity projection.
glm::vec4 marchProjection(const MarchContext& context, const Ray& ray, glm::vec2 span,
                          float offset) {
    if (sampleCount(span, context.stepLocal) == 0) {
        return glm::vec4(0.0f);
    }
    const glm::vec4 rgba = classify(context, projectedValue(context, ray, span, offset));
    return {glm::vec3(rgba) * rgba.a, rgba.a};
}

// The ray parameter of the first crossing of the iso value (crossesIso, isoFraction), if any.
// With bricks, a brick that holds no crossing is leapt over; only the step into it is tested
// (from a sample of a brick that holds one: a run of bricks that hold none lies on one side),
// and the sample before the next brick that holds one is read again. So every step that could
// cross is tested with the values the plain loop would use, and the picture stays the same.
std::optional<float> isoCrossing(const MarchContext& context, const Ray& ray, glm::vec2 span,
                                 float offset) {
    const int count = sampleCount(span, context.stepLocal);
    const auto tOf = [&](int k) { return span.x + (float(k) + offset) * context.stepLocal; };
    const auto valueAt = [&](int k) {
        return sampleVolume(context, ray.origin + tOf(k) * ray.direction);
    };
    const float iso = context.isoValue;
    std::optional<float> previous;  // the value of sample k - 1, where it is known
    const auto crossingBefore = [&](int k, float value) -> std::optional<float> {
        if (previous && crossesIso(*previous, value, iso)) {
            return tOf(k - 1) + isoFraction(*previous, value, iso) * context.stepLocal;
        }
        return std::nullopt;
    };
    for (int k = 0; k < count;) {
        const glm::vec3 local = ray.origin + tOf(k) * ray.direction;
        if (context.bricks) {
            const glm::ivec3 brick = brickAt(context, local);
            if (!brickHoldsIso(context.bricks->range(brick), iso)) {
                if (previous) {
                    if (const auto t = crossingBefore(k, sampleVolume(context, local))) {
                        return t;
                    }
                    previous.reset();
                }
                const float exit = brickExit(context, ray, brick);
                k = std::max(k + 1, firstSampleFrom(exit, span, context.stepLocal, offset));
                continue;
            }
            if (!previous && k > 0) {
                previous = valueAt(k - 1);
            }
        }
        const float value = sampleVolume(context, local);
        if (const auto t = crossingBefore(k, value)) {
            return t;
        }
        previous = value;
        ++k;
    }
    return std::nullopt;
}

// The isosurface: opaque, in the transfer function's colour at the iso value, shaded with the
// gradient where the ray crosses it. Compositing order does not apply (one surface point).
glm::vec4 marchIso(const MarchContext& context, const Ray& ray, glm::vec2 span, float offset) {
    const std::optional<float> t = isoCrossing(context, ray, span, offset);
    if (!t) {
        return glm::vec4(0.0f);
    }
    glm::vec3 colour(classify(context, context.isoValue));
    if (context.settings.shading) {
        const glm::vec3 local = ray.origin + *t * ray.direction;
        colour = shade(context.settings.phong, colour, gradientAt(context, local), ray.direction);
    }
    return {colour, 1.0f};
}

glm::vec4 marchFor(const MarchContext& context, const Ray& ray, glm::vec2 span, float offset) {
    switch (context.settings.mode) {
        case RenderMode::DirectVolumeRendering:
            return marchDvr(context, ray, span, offset);
        case RenderMode::MaximumIntensityProjection:
            return marchMip(context, ray, span, offset);
        case RenderMode::MinimumIntensityProjection:
        case RenderMode::AverageIntensityProjection:
            return marchProjection(context, ray, span, offset);
        case RenderMode::Isosurface:
            return marchIso(context, ray, span, offset);
    }
    return glm::vec4(0.0f);
}

glm::vec4 renderPixel(const MarchContext& context, const glm::mat4& worldFromClip, int column,
                      int row, int width, int height, const OpaqueLayer* under) {
    const Ray worldRay = rayThroughPixel(worldFromClip, column, row, width, height);
    const glm::vec3 origin = glm::vec3(context.localFromWorld * glm::vec4(worldRay.origin, 1.0f));
    const glm::vec3 direction =
        glm::normalize(glm::mat3(context.localFromWorld) * worldRay.direction);
    const Ray ray{origin, direction};
    glm::vec2 span = intersectBox(ray, context);
    span.x = std::max(span.x, 0.0f);  // a camera inside the box starts at the near plane
    if (under) {
        span.y = std::min(span.y, sceneDepthLimit(worldFromClip, context.localFromWorld, ray,
                                                  under->depth, column, row, width, height));
    }
    glm::vec4 volume(0.0f);
    if (span.x < span.y) {
        const float offset = context.settings.jitter
                                 ? jitterFraction(column, row, context.settings.jitterFrame)
                                 : 0.5f;
        volume = marchFor(context, ray, span, offset);
    }
    const glm::vec3 behind =
        under ? glm::vec3(under->colour.at(column, row)) : context.settings.background;
    const glm::vec3 rgb = glm::vec3(volume) + (1.0f - volume.a) * behind;
    return {rgb, volume.a};
}

}  // namespace reference

using namespace reference;

// The hash is written once, in the file the shaders include too; GLSL's uint is unsigned here.
using uint = unsigned;
#include "jitter_fraction.glsl"

Image renderCpu(const VolumeScene& scene, const OrbitCamera& camera, const RenderSettings& settings,
                int width, int height, int threads) {
    const float aspect = float(width) / float(height);
    return renderCpu(scene, camera.viewMatrix(), camera.projectionMatrix(aspect), settings, width,
                     height, threads);
}

Image renderCpu(const VolumeScene& scene, const glm::mat4& view, const glm::mat4& projection,
                const RenderSettings& settings, int width, int height, int threads,
                const OpaqueLayer* under) {
    const SceneWithGradients withGradients(scene, settings);
    const MarchContext context = makeContext(withGradients.scene(), settings);
    const glm::mat4 worldFromClip = glm::inverse(projection * view);
    Image image(width, height);
    const int workers =
        threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
    {
        // The threads join at the end of this block, before the image is returned.
        std::vector<std::jthread> pool;
        for (int worker = 0; worker < workers; ++worker) {
            pool.emplace_back([&, worker] {
                for (int row = worker; row < height; row += workers) {
                    for (int column = 0; column < width; ++column) {
                        image.at(column, row) =
                            renderPixel(context, worldFromClip, column, row, width, height, under);
                    }
                }
            });
        }
    }
    return image;
}

}  // namespace voxscope::core
