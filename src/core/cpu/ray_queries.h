#pragma once

#include <optional>

#include "core/cpu/volume_scene.h"
#include "core/scene/camera.h"
#include "core/scene/render_settings.h"

namespace voxscope::core {

/// Where a world ray first sees the volume as the picture shows it: the world distance along
/// the ray (unit direction) of the first sample at which the opacity composited front to back
/// reaches `opacity` (DVR), or of the ray's largest value where its transfer-function opacity
/// reaches `opacity` (MIP); nullopt where the ray stays more transparent than that. Samples at
/// the segment centres, as renderCpu without jitter. For picking.
std::optional<float> visibleDistance(const VolumeScene& scene, const RenderSettings& settings,
                                     const Ray& worldRay, float opacity);

/// The value a world ray shows most (raw stored units), for a click that adds a transfer-function
/// peak: in DVR the sampled value where the opacity composited front to back first reaches half
/// of the ray's final opacity; in MIP the ray's largest value; where the ray shows little (final
/// opacity under kSeenOpacity: the picture there is mostly background), its largest value too,
/// so that a click on a structure the function hides still finds it, and a click beside the
/// object does not pick the faint haze of air. Samples as visibleDistance does; nullopt where
/// the ray misses the (cut) box.
std::optional<float> halfOpacityValue(const VolumeScene& scene, const RenderSettings& settings,
                                      const Ray& worldRay);
inline constexpr float kSeenOpacity = 0.1f;

}  // namespace voxscope::core
