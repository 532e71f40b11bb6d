#include "cli/render_command.h"

#include "core/cpu_ray_marcher.h"
#include "core/input_error.h"
#include "core/transfer_function_io.h"
#include "core/volume_source.h"

namespace voxscope::cli {

void runRender(const RenderOptions& options, const std::string& outputPng) {
    const RenderJob job = makeRenderJob(options);
    if (!job.cpuRenderer) {
        // The OpenGL ray marcher is the next step of issue 3; until then say so plainly.
        throw core::InputError(
            "--renderer gpu: expected a build with the OpenGL renderer, "
            "found none yet; use --renderer cpu");
    }
    const core::Volume volume = core::openVolume(options.source);
    const core::TransferFunction transferFunction =
        options.transferFunctionFile.empty()
            ? core::TransferFunction()
            : core::readTransferFunction(options.transferFunctionFile).function;
    const core::VolumeScene scene{volume, transferFunction, core::defaultValueDomain(volume)};
    core::Image image = core::renderCpu(scene, job.camera, job.settings, job.width, job.height);
    for (glm::vec4& pixel : image.pixels) {
        pixel.a = 1.0f;  // the picture is composited over an opaque background
    }
    core::writePng(outputPng, image);
}

}  // namespace voxscope::cli
