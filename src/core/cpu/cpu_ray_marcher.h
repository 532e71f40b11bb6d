#pragma once

#include <glm/mat4x4.hpp>
#include <optional>
#include <vector>

#include "core/base/image.h"
#include "core/cpu/volume_scene.h"
#include "core/scene/camera.h"
#include "core/scene/render_settings.h"

namespace voxscope::core {

/// The CPU reference ray marcher: the oracle of the GPU path, written to mirror the shader
/// function by function (intersectBox, sampleVolume, classify, correctOpacity, gradientAt,
/// shade, compositing) with the constants of shaders/ray_march_constants.glsl.
///
/// Each pixel's rgb is the volume composited over settings.background; its alpha is the
/// volume's own accumulated opacity (0 where the ray missed), so tests can read both.
/// Rows are shared out over `threads` threads (0: one per hardware thread).
Image renderCpu(const VolumeScene& scene, const OrbitCamera& camera, const RenderSettings& settings,
                int width, int height, int threads = 0);

/// The opaque scene a volume is drawn into: its colours, and its window depth per pixel in
/// [0, 1] as OpenGL stores it (1 where nothing was drawn), both width x height, row 0 at the
/// top. Rays end where the scene's surfaces lie, and the volume is composited over its colours.
struct OpaqueLayer {
    const Image& colour;
    const std::vector<float>& depth;
};

/// The same for any camera given as view and projection matrices (OpenGL clip space), and,
/// when `under` is given, into that opaque scene instead of over settings.background, as the
/// GPU path does with the scene's depth texture.
Image renderCpu(const VolumeScene& scene, const glm::mat4& view, const glm::mat4& projection,
                const RenderSettings& settings, int width, int height, int threads = 0,
                const OpaqueLayer* under = nullptr);

/// The fraction in [0, 1) by which jitter moves the first sample of pixel (column, row) in
/// frame `frame` of an accumulation (RenderSettings::jitterFrame): a fixed integer hash, so
/// jittered images are reproducible, and each further frame moves it on by the golden ratio
/// (mod 1). Defined by the shaders' own code (shaders/jitter_fraction.glsl), so the GPU
/// jitters each pixel by exactly the same fraction.
float jitterFraction(unsigned column, unsigned row, unsigned frame = 0);

}  // namespace voxscope::core
