#pragma once

#include "cli/render_options.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"

namespace voxscope::cli {

/// A transfer function with the raw value domain its 256 entries span.
struct TransferLook {
    core::TransferFunction function;
    core::ValueDomain domain;
};

/// The transfer function that --tf, --preset and --tf-range ask for (core::resolveLook), made
/// for the loaded volume, with the raw value domain it spans; a Slicer preset's Phong values go
/// into job.settings, and its shading on or off unless --shading was given, and its gradient
/// opacity unless --gradient-opacity is off. In a projection mode without --tf (or with --tf
/// auto) and without --tf-range, the radiograph's grey over the window of what the job's camera
/// sees projected (core/cpu/projection_look.h). Throws core::InputError.
TransferLook loadTransferFunction(const RenderOptions& options, const core::Volume& volume,
                                  RenderJob& job);

}  // namespace voxscope::cli
