#include "cli/job_look.h"

#include <optional>

#include "core/cpu/projection_look.h"
#include "core/io/transfer_look.h"

namespace voxscope::cli {

namespace {

// A projection read like a radiograph (contracts section 6) where the user named no function
// and no range: --tf absent or auto.
bool wantsProjectionLook(const RenderOptions& options, const RenderJob& job) {
    const std::string& file = options.transferFunctionFile;
    return core::isProjection(job.settings.mode) && (file.empty() || file == "auto") &&
           options.transferRange.empty();
}

}  // namespace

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
    const TransferLook resolved{look.function, core::lookDomain(look, volume)};
    if (!wantsProjectionLook(options, job)) {
        return resolved;
    }
    const std::optional<core::ValueDomain> window =
        core::projectionWindowOf(volume, job.settings, job.camera, {job.width, job.height});
    return window ? TransferLook{core::opaqueGreyRamp(), *window} : resolved;
}

}  // namespace voxscope::cli
