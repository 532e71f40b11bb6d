#include "cli/render_command.h"

#include <optional>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast_ray_caster.h"
#include "core/io/transfer_function_io.h"
#include "core/io/volume_source.h"
#include "core/volume/brick_grid.h"
#include "render/headless_context.h"
#include "render/headless_volume_renderer.h"

namespace voxscope::cli {

core::TransferFunction loadTransferFunction(const std::string& file) {
    return file.empty() ? core::TransferFunction() : core::readTransferFunction(file).function;
}

core::Image renderImage(const RenderJob& job, const core::Volume& volume,
                        const core::TransferFunction& transferFunction) {
    if (job.renderer != Renderer::Gpu) {
        core::VolumeScene scene{volume, transferFunction, core::defaultValueDomain(volume)};
        const std::optional<core::BrickGrid> bricks =
            job.settings.emptySpaceSkipping ? std::optional<core::BrickGrid>(volume) : std::nullopt;
        scene.bricks = bricks ? &*bricks : nullptr;
        return job.renderer == Renderer::Cpu ? core::renderFast(scene, job.camera, job.settings,
                                                                job.width, job.height, job.threads)
                                             : core::renderCpu(scene, job.camera, job.settings,
                                                               job.width, job.height, job.threads);
    }
    render::HeadlessVolumeRenderer gpu(job.width, job.height);
    gpu.upload(volume, transferFunction, core::readsPrecomputedGradients(job.settings));
    gpu.draw(job.camera, job.settings);
    return gpu.read();
}

void runRender(const RenderOptions& options, const std::string& outputPng, std::ostream& notes) {
    const RenderJob job = makeRenderJob(options);
    const core::Volume volume = core::openVolume(options.source, options.series);
    const core::TransferFunction transferFunction =
        loadTransferFunction(options.transferFunctionFile);
    core::Image image;
    try {
        image = renderImage(job, volume, transferFunction);
    } catch (const render::NoOpenGlContext& e) {
        // The same picture within 40 dB (the GL tests' bound), rather than none; the fast one,
        // since a machine without OpenGL 3.3 is where speed matters.
        notes << "voxscope: " << e.what() << "; rendered with the fast CPU renderer instead\n";
        RenderJob onCpu = job;
        onCpu.renderer = Renderer::Cpu;
        image = renderImage(onCpu, volume, transferFunction);
    }
    for (glm::vec4& pixel : image.pixels) {
        pixel.a = 1.0f;  // the picture is composited over an opaque background
    }
    core::writePng(outputPng, image);
}

}  // namespace voxscope::cli
