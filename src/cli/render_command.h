#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "cli/render_options.h"
#include "core/base/image.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/volume.h"

namespace voxscope::cli {

/// A transfer function with the raw value domain its 256 entries span.
struct TransferLook {
    core::TransferFunction function;
    core::ValueDomain domain;
};

/// The transfer function that --tf, --preset and --tf-range ask for, made for the loaded volume,
/// over the range --tf-range gives (default the volume's [min, max]): the ramp when --tf is
/// empty; `auto`, core::automaticTransferFunction of the volume's histogram over that range; a
/// .xml file, the 3D Slicer preset (core/io/slicer_presets.h) in data units, whose Phong values
/// go into job.settings, and its shading on or off unless --shading was given; any other file,
/// the ParaView preset, stretched onto the range, or with `--tf-range file` over its own x
/// values as data units. Throws core::InputError.
TransferLook loadTransferFunction(const RenderOptions& options, const core::Volume& volume,
                                  RenderJob& job);

/// One picture with the job's renderer (GPU: a fresh headless context): the average of
/// job.accumulate jittered frames, or one frame as the settings say. Pixels as the CPU
/// reference gives them: rgb over the background, alpha the volume's own opacity.
/// domain: the raw values the function's entries span; none: the volume's default.
core::Image renderImage(const RenderJob& job, const core::Volume& volume,
                        const core::TransferFunction& transferFunction,
                        std::optional<core::ValueDomain> domain = std::nullopt);

/// `voxscope render FILE -o OUT.png [options]`. Throws core::InputError on bad input. Where no
/// OpenGL 3.3 context can be made, the picture comes from the CPU reference, and one line on
/// `notes` says so.
void runRender(const RenderOptions& options, const std::string& outputPng, std::ostream& notes);

}  // namespace voxscope::cli
