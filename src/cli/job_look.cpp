#include "cli/job_look.h"

#include "core/io/transfer_look.h"

namespace voxscope::cli {

TransferLook loadTransferFunction(const RenderOptions& options, const core::Volume& volume,
                                  RenderJob& job) {
    core::Look look = core::resolveLook(lookOptions(options), &volume);
    if (options.gradientOpacity == "off") {
        look.gradientOpacity.reset();
    }
    const bool shading = job.settings.shading;
    job.settings = core::withLook(job.settings, look);
    if (options.shadingGiven) {
        job.settings.shading = shading;  // --shading overrides a preset's
    }
    return {look.function, core::lookDomain(look, volume)};
}

}  // namespace voxscope::cli
