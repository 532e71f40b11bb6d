#pragma once

// How a projection (maximum, minimum or average intensity) looks before the user picks a
// transfer function (contracts section 6, "Projections' default look"): read like a radiograph,
// grey through a window over the values the projection shows, not the volume's values. A
// maximum along a ray is brighter, and a mean darker, than most voxels, so the volume's own
// window leaves MIP saturated and the average black.
#include <glm/mat4x4.hpp>
#include <optional>
#include <vector>

#include "core/cpu/volume_scene.h"
#include "core/scene/camera.h"
#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"

namespace voxscope::core {

/// Whether the mode draws one value per ray: the largest, the smallest or the mean.
bool isProjection(RenderMode mode);

/// The raw values the projection of the scene (settings.mode, isProjection) draws at the
/// centres of a side x side grid of pixels of the view (worldFromClip), as the reference
/// samples them without jitter; rays that miss the cut box are left out.
std::vector<float> projectedValues(const VolumeScene& scene, const RenderSettings& settings,
                                   const glm::mat4& worldFromClip, int side);

/// Rays of the grid that projectionWindow looks through: enough for a stable percentile
/// (16384 values), few enough to take a few tens of milliseconds on one core.
inline constexpr int kProjectionWindowGrid = 128;
/// The share of the projected values below the window and above it, as the slice views'
/// automatic window leaves out the extremes (kRobustLowFraction, kRobustHighFraction).
inline constexpr double kProjectionWindowTail = 0.005;

/// The raw window over projected values: from the value kProjectionWindowTail of them lie
/// below to the one the same share lie above. None where there are no values or they span
/// no interval.
std::optional<ValueDomain> projectionWindow(std::vector<float> values);

/// The window of the projection (settings.mode) of a volume placed as a volume opened alone is
/// (volumeAloneScene), seen from `camera` in a view of `size` pixels: projectionWindow over
/// the values of a kProjectionWindowGrid grid of its rays.
std::optional<ValueDomain> projectionWindowOf(const Volume& volume, const RenderSettings& settings,
                                              const OrbitCamera& camera, glm::ivec2 size);

/// A radiograph's function for a window used as its value domain: grey from black at the
/// window's low end to white at its high end, opaque everywhere (entry i = (i, i, i, 255) / 255).
TransferFunction opaqueGreyRamp();

}  // namespace voxscope::core
