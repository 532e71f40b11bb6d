#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "core/base/image.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "core/scene/camera.h"
#include "core/scene/render_settings.h"

namespace voxscope::core {

/// The fast CPU ray caster: the same inputs, samples and picture as renderCpu (the reference,
/// its oracle), made fast by per-frame tables (opacity corrected for the step, the specular
/// power), per-ray stepping in voxel coordinates, trilinear fetches with precomputed strides,
/// brick leaps taken once per brick instead of tested per sample, and tiles of rays spread over
/// all cores by TBB. Pixels depend only on their own ray, so `threads` (0: all cores) never
/// changes the picture.
Image renderFast(const VolumeScene& scene, const glm::mat4& view, const glm::mat4& projection,
                 const RenderSettings& settings, int width, int height, int threads = 0,
                 const OpaqueLayer* under = nullptr);

Image renderFast(const VolumeScene& scene, const OrbitCamera& camera,
                 const RenderSettings& settings, int width, int height, int threads = 0);

/// How many samples a frame of the volume (node at the origin, unturned) takes without leaps
/// or early termination: every pixel's ray, sampleCount over its span through the box. The
/// most a ray marcher can fetch at this step, so samples per second can be held against a
/// machine's trilinear-fetch rate (voxscope bench).
std::uint64_t samplesWithoutLeaps(const Volume& volume, const OrbitCamera& camera,
                                  const RenderSettings& settings, int width, int height);

}  // namespace voxscope::core
