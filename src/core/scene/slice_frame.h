#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <utility>

#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"
#include "core/volume/volume_slice.h"

namespace voxscope::core {

/// Everything a slice view shows, as a value (the slice surface's ViewFrame): which plane of
/// which data, how its values become colours, and the marks drawn over it. The data is shared
/// with the document, never copied; the versions say when the samples or the colours must be
/// made again.
struct SliceFrame {
    std::shared_ptr<const Volume> volume;  // null: nothing to show
    std::uint64_t volumeVersion = 0;
    std::optional<SliceAxis> axis;  // none: the view shows its scene instead
    SlicePlane plane;
    /// Grey through this window (data units), or the transfer function's colours over
    /// `valueDomain` (raw stored values) where throughTransferFunction is set.
    WindowLevel window;
    bool throughTransferFunction = false;
    TransferFunction transferFunction;
    std::uint64_t transferVersion = 0;
    ValueDomain valueDomain;
    std::optional<glm::dvec3> crosshair;  // patient mm
    /// A measurement's ends in slice pixel positions (centres at whole numbers).
    std::optional<std::pair<glm::dvec2, glm::dvec2>> ruler;
};

}  // namespace voxscope::core
