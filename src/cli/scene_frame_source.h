#pragma once

#include "cli/render_options.h"
#include "core/scene/view_frame.h"

namespace voxscope::cli {

/// `render --scene S.json` (contracts section 6): the scene's perspective view with its volume,
/// transfer function (with its peaks), range and settings and its primitives, as the
/// application's 3D view draws it, with nothing selected, over the settings' background. The
/// camera options given on the command line override the scene's camera; with --tf, --preset
/// or --tf-range the look comes from them instead of the scene. A relative volume path is
/// relative to the scene file's folder. Sets job.camera and job.settings to what the frame
/// uses. Throws core::InputError.
core::ViewFrame sceneFrame(const RenderOptions& options, RenderJob& job);

}  // namespace voxscope::cli
