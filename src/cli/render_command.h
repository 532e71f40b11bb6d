#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "cli/job_look.h"
#include "cli/render_options.h"
#include "core/base/image.h"
#include "core/scene/view_frame.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/volume.h"

namespace voxscope::cli {

/// The frame the commands draw of a volume alone: one volume node placed as the application
/// places it (core::volumeAloneScene), the job's camera, size and settings, and the volume's
/// bricks and gradients as core::stillVolume makes them. domain: the raw values the function's
/// entries span; none: the volume's default.
core::ViewFrame volumeFrame(const RenderJob& job, std::shared_ptr<const core::Volume> volume,
                            const core::TransferFunction& transferFunction,
                            std::optional<core::ValueDomain> domain = std::nullopt);

/// One picture of the frame with the job's renderer (cli::FrameRenderer; GPU: a fresh headless
/// context): the average of job.accumulate jittered frames, or one frame with job.settings.
/// Throws render::NoOpenGlContext for the GPU without OpenGL 3.3.
core::Image renderFrame(const RenderJob& job, core::ViewFrame frame);

/// renderFrame of volumeFrame: pixels with rgb over the background; alpha the volume's own
/// opacity on the CPU renderers, 1 on the GPU.
core::Image renderImage(const RenderJob& job, const core::Volume& volume,
                        const core::TransferFunction& transferFunction,
                        std::optional<core::ValueDomain> domain = std::nullopt);

/// `voxscope render FILE -o OUT.png [options]`, or `render --scene S.json -o OUT.png`
/// (sceneFrame). Throws core::InputError on bad input. Where no OpenGL 3.3 context can be made,
/// the picture comes from the fast CPU renderer, and one line on `notes` says so.
void runRender(const RenderOptions& options, const std::string& outputPng, std::ostream& notes);

}  // namespace voxscope::cli
