#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <optional>

#include "core/volume/volume_slice.h"

namespace voxscope::core {

/// How the slice views show the volume's values: one window for all of them, as
/// Slicer keeps one per volume; undoable like the render settings.
struct SliceDisplay {
    std::optional<WindowLevel> window;     // data units; none: automatic (robustWindowLevel)
    bool throughTransferFunction = false;  // the function's colours instead of grey
    bool operator==(const SliceDisplay&) const = default;
};

/// What one 2D view shows: the scene (no axis) or a slice at a position in mm along the
/// plane's normal (none: the middle slice).
struct SliceViewChoice {
    std::optional<SliceAxis> axis;
    std::optional<double> positionMm;
    bool operator==(const SliceViewChoice&) const = default;
};

/// The slice views' state as the scene file keeps it: the display, the crosshair shared by
/// the views, and each 2D view's choice (top, front, side).
struct SliceState {
    static constexpr std::size_t kViews = 3;
    SliceDisplay display;
    std::optional<glm::dvec3> crosshair;  // patient mm (LPS; raw volumes: voxel axes)
    std::array<SliceViewChoice, kViews> views;
    bool operator==(const SliceState&) const = default;
};

}  // namespace voxscope::core
