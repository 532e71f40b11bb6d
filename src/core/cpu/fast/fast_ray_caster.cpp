#include "core/cpu/fast/fast_ray_caster.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vector_relational.hpp>
#include <limits>
#include <optional>

#include "core/cpu/fast/fast_march.h"
#include "core/cpu/pixel_rays.h"
#include "core/cpu/ray_steps.h"
#include "core/scene/volume_cut.h"
#include "core/volume/gradient_volume.h"

namespace voxscope::core {

namespace {

// Rays per tile side: 16 x 16 rays share bricks and cache lines, and a 512 x 512 frame makes
// 1024 tiles, plenty for TBB to balance cores whose tiles differ in cost.
constexpr int kTileSize = 16;

// The pixels whose rays may meet a box, columns [left, right) and rows [top, bottom): the
// rectangle around its projected corners, with a margin for rounding. Every pixel where the box
// lies partly behind the eye (or on its plane), since there projected corners bound nothing.
struct PixelBounds {
    int left, top, right, bottom;

    bool holds(int column, int row) const {
        return column >= left && column < right && row >= top && row < bottom;
    }
};

PixelBounds boxPixelBounds(const glm::mat4& clipFromLocal, const LocalBox& box, int width,
                           int height) {
    const PixelBounds everything{0, 0, width, height};
    glm::vec2 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 local((corner & 1) ? box.high.x : box.low.x,
                              (corner & 2) ? box.high.y : box.low.y,
                              (corner & 4) ? box.high.z : box.low.z);
        const glm::vec4 clip = clipFromLocal * glm::vec4(local, 1.0f);
        constexpr float kInFront = 1e-4f;  // of the camera's distance unit
        if (!(clip.w > kInFront)) {
            return everything;
        }
        // rayThroughPoint's pixel from normalised device coordinates, y down.
        const glm::vec2 pixel((clip.x / clip.w + 1.0f) * 0.5f * float(width),
                              (1.0f - clip.y / clip.w) * 0.5f * float(height));
        low = glm::min(low, pixel);
        high = glm::max(high, pixel);
    }
    // Two pixels of margin cover the rounding of the corners' projection and of the rays.
    constexpr float kMargin = 2.0f;
    const auto clampTo = [](float value, int size) {
        return int(std::clamp(value, 0.0f, float(size)));
    };
    return {
        clampTo(std::floor(low.x - kMargin), width), clampTo(std::floor(low.y - kMargin), height),
        clampTo(std::ceil(high.x + kMargin), width), clampTo(std::ceil(high.y + kMargin), height)};
}

// What every pixel's ray setup shares: the matrices, in the reference's spaces.
struct FrameSetup {
    glm::mat4 worldFromClip;
    glm::mat4 localFromWorld;
    glm::vec3 voxelPerLocal;  // local to voxel coordinates: voxel = local * this + offset
    glm::vec3 voxelAtOrigin;
    float stepLocal;
    int width;
    int height;
    PixelRays rays;  // rayThroughPixel's
    const OpaqueLayer* under;
    std::optional<LocalBox> occupied;  // FastMarch::occupiedBox
    PixelBounds volumeBounds;          // no ray outside them meets the (cut) box's visible part
};

// The box where samples may show: the crop box, within the occupied box where there is one.
// Low above high on some axis where nothing shows.
LocalBox visibleBox(const FastMarch& march, const CropBox& crop) {
    LocalBox box = croppedBox(march.geometry().extent, crop);
    if (const std::optional<LocalBox>& occupied = march.occupiedBox()) {
        box = {glm::max(box.low, occupied->low), glm::min(box.high, occupied->high)};
    }
    return box;
}

FrameSetup makeFrameSetup(const VolumeScene& scene, const FastMarch& march, const glm::mat4& view,
                          const glm::mat4& projection, const RenderSettings& settings, int width,
                          int height, const OpaqueLayer* under) {
    const VolumeGeometry& geometry = march.geometry();
    const glm::vec3 voxelPerLocal = geometry.dims / geometry.extent;
    const LocalBox visible = visibleBox(march, settings.crop);
    const bool nothing = glm::any(glm::greaterThan(visible.low, visible.high));
    const PixelBounds bounds =
        nothing ? PixelBounds{0, 0, 0, 0}
                : boxPixelBounds(projection * view * scene.worldFromLocal, visible, width, height);
    return {glm::inverse(projection * view),
            glm::inverse(scene.worldFromLocal),
            voxelPerLocal,
            0.5f * geometry.dims - 0.5f,
            settings.stepVoxels * geometry.voxelLocal,
            width,
            height,
            PixelRays(glm::inverse(projection * view), width, height),
            under,
            march.occupiedBox(),
            bounds};
}

// The reference's sample count and positions (sampleCount, tOf), as a ray in voxel coordinates.
VoxelRay voxelRay(const FrameSetup& frame, const Ray& ray, glm::vec2 span, float offset) {
    const int count = sampleCount(span, frame.stepLocal);
    const glm::vec3 firstLocal = ray.origin + (span.x + offset * frame.stepLocal) * ray.direction;
    const glm::vec3 step = ray.direction * frame.stepLocal * frame.voxelPerLocal;
    return {firstLocal * frame.voxelPerLocal + frame.voxelAtOrigin, step, 1.0f / step, count};
}

// The DVR samples of the ray outside the occupied box are transparent: the ray takes only
// those from the one before its entry to the one after its exit (a sample of slack each side
// for rounding). Sample positions stay as they were: they hang on the whole span's start.
void keepOccupiedSamples(VoxelRay& voxels, const Ray& ray, glm::vec2 span, float offset,
                         const LocalBox& occupied, float stepLocal) {
    const glm::vec2 inside = intersectSlabs(ray, occupied.low, occupied.high);
    if (!(inside.x <= inside.y)) {
        voxels.first = voxels.count;  // misses it
        return;
    }
    // Sample k lies at t = span.x + (offset + k) * stepLocal.
    const auto sampleAt = [&](float t) {
        return std::clamp((t - span.x) / stepLocal - offset, 0.0f, float(voxels.count));
    };
    voxels.first = std::max(int(sampleAt(inside.x)) - 1, 0);
    voxels.count = std::min(ceilToInt(sampleAt(inside.y)) + 1, voxels.count);
}

// What a pixel whose ray meets no volume shows.
glm::vec4 backgroundPixel(const FrameSetup& frame, const RenderSettings& settings, int column,
                          int row) {
    const glm::vec3 behind =
        frame.under ? glm::vec3(frame.under->colour.at(column, row)) : settings.background;
    return {behind, 0.0f};
}

glm::vec4 renderPixel(const FastMarch& march, const FrameSetup& frame,
                      const RenderSettings& settings, const PixelRays::Row& rays, int column,
                      int row) {
    if (!frame.volumeBounds.holds(column, row)) {
        return backgroundPixel(frame, settings, column, row);  // saves the ray set-up
    }
    const Ray worldRay = rays.ray(column);
    const glm::vec3 origin = glm::vec3(frame.localFromWorld * glm::vec4(worldRay.origin, 1.0f));
    const glm::vec3 direction =
        glm::normalize(glm::mat3(frame.localFromWorld) * worldRay.direction);
    const Ray ray{origin, direction};
    glm::vec2 span = cutSpan(ray, march.geometry().extent, settings.crop, settings.clip);
    span.x = std::max(span.x, 0.0f);  // a camera inside the box starts at the near plane
    if (frame.under) {
        span.y = std::min(
            span.y, sceneDepthLimit(frame.worldFromClip, frame.localFromWorld, ray,
                                    frame.under->depth, column, row, frame.width, frame.height));
    }
    glm::vec4 volume(0.0f);
    if (span.x < span.y) {
        const float offset =
            settings.jitter ? jitterFraction(column, row, settings.jitterFrame) : 0.5f;
        VoxelRay voxels = voxelRay(frame, ray, span, offset);
        if (frame.occupied) {
            keepOccupiedSamples(voxels, ray, span, offset, *frame.occupied, frame.stepLocal);
        }
        volume = march.march(voxels, direction);
    }
    const glm::vec3 behind =
        frame.under ? glm::vec3(frame.under->colour.at(column, row)) : settings.background;
    return {glm::vec3(volume) + (1.0f - volume.a) * behind, volume.a};
}

void renderTiles(const FastMarch& march, const FrameSetup& frame, const RenderSettings& settings,
                 Image& image) {
    using Tiles = tbb::blocked_range2d<int>;
    // Each task writes only its own tile's pixels.
    tbb::parallel_for(
        Tiles(0, frame.height, kTileSize, 0, frame.width, kTileSize), [&](const Tiles& tile) {
            for (int row = tile.rows().begin(); row < tile.rows().end(); ++row) {
                const PixelRays::Row rays = frame.rays.row(row);
                for (int column = tile.cols().begin(); column < tile.cols().end(); ++column) {
                    image.at(column, row) = renderPixel(march, frame, settings, rays, column, row);
                }
            }
        });
}

}  // namespace

Image renderFast(const VolumeScene& scene, const glm::mat4& view, const glm::mat4& projection,
                 const RenderSettings& settings, int width, int height, int threads,
                 const OpaqueLayer* under) {
    const SceneWithGradients withGradients(scene, settings);
    const FastMarch march(withGradients.scene(), settings);
    const FrameSetup frame =
        makeFrameSetup(scene, march, view, projection, settings, width, height, under);
    Image image(width, height);
    if (threads > 0) {
        tbb::task_arena arena(threads);
        arena.execute([&] { renderTiles(march, frame, settings, image); });
    } else {
        renderTiles(march, frame, settings, image);
    }
    return image;
}

Image renderFast(const VolumeScene& scene, const OrbitCamera& camera,
                 const RenderSettings& settings, int width, int height, int threads) {
    const float aspect = float(width) / float(height);
    return renderFast(scene, camera.viewMatrix(), camera.projectionMatrix(aspect), settings, width,
                      height, threads);
}

std::uint64_t samplesWithoutLeaps(const Volume& volume, const OrbitCamera& camera,
                                  const RenderSettings& settings, int width, int height) {
    const VolumeGeometry geometry(volume);
    const float aspect = float(width) / float(height);
    const glm::mat4 worldFromClip =
        glm::inverse(camera.projectionMatrix(aspect) * camera.viewMatrix());
    const float stepLocal = settings.stepVoxels * geometry.voxelLocal;
    const glm::vec3 halfExtent = 0.5f * geometry.extent;
    std::uint64_t samples = 0;
    for (int row = 0; row < height; ++row) {
        for (int column = 0; column < width; ++column) {
            const Ray ray = rayThroughPixel(worldFromClip, column, row, width, height);
            glm::vec2 span = intersectSlabs(ray, -halfExtent, halfExtent);
            span.x = std::max(span.x, 0.0f);
            if (span.x < span.y) {
                samples += std::uint64_t(sampleCount(span, stepLocal));
            }
        }
    }
    return samples;
}

}  // namespace voxscope::core
