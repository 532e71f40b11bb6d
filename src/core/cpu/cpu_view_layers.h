#pragma once

#include "core/base/image.h"
#include "core/scene/view_frame.h"

namespace voxscope::core {

/// Which CPU ray marcher draws a frame's volume.
enum class CpuMarcher {
    Fast,       // the fast caster (renderFast), what the application's CPU views use
    Reference,  // the CPU reference (renderCpu), the oracle
};

/// A view's frame drawn on the CPU, as the GPU path draws it (core::composeView): the scene's
/// primitives with the selection outlined (rasterizeScene), then the volume ray-marched into
/// them with the primitives' depth. frame.drawSize() pixels, row 0 at the top: rgb the
/// picture, alpha the volume's own opacity. Rows are shared out over `threads` threads (0: one
/// per hardware thread). Reads only the frame, so it may run on any thread.
Image drawViewOnCpu(const ViewFrame& frame, CpuMarcher marcher = CpuMarcher::Fast, int threads = 0);

}  // namespace voxscope::core
