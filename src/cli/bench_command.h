#pragma once

#include <ostream>

#include "cli/render_options.h"

namespace voxscope::cli {

/// `voxscope bench FILE [options]`: one untimed warm-up frame, then `frames` timed frames, frame f
/// at azimuth + 360 f / frames; a frame counts as done only when the GPU has finished it
/// (glFinish). Prints one JSON object (contracts section 4). Throws core::InputError.
void runBench(const RenderOptions& options, int frames, std::ostream& out);

}  // namespace voxscope::cli
