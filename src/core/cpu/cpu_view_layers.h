#pragma once

#include "core/base/image.h"
#include "core/scene/view_frame.h"

namespace voxscope::core {

/// A view's frame drawn on the CPU, as the GPU path draws it (core::composeView): the scene's
/// primitives with the selection outlined (rasterizeScene), then the volume ray-marched into
/// them (renderCpu with the primitives' depth). frame.drawSize() pixels, row 0 at the top.
/// Reads only the frame, so it may run on any thread.
Image drawViewOnCpu(const ViewFrame& frame);

}  // namespace voxscope::core
