#include "cli/render_command.h"

#include <functional>
#include <memory>
#include <optional>

#include "cli/frame_renderer.h"
#include "cli/scene_frame_source.h"
#include "core/base/input_error.h"
#include "core/io/transfer_look.h"
#include "core/io/volume_source.h"
#include "core/scene/still_frame.h"
#include "core/transfer/colour_legend.h"
#include "render/headless_context.h"

namespace voxscope::cli {

namespace {

// Draws job.accumulate frames, frame k with RenderSettings::jitterFrame k, and returns their
// average (one plain frame when accumulate is 1). One set-up for all of them: the GPU context
// and upload, or the CPU's bricks and gradients.
core::Image averageFrames(
    const RenderJob& job,
    const std::function<core::Image(const core::RenderSettings&)>& drawFrame) {
    if (job.accumulate <= 1) {
        return drawFrame(job.settings);
    }
    core::RenderSettings settings = job.settings;
    settings.jitter = true;  // identical frames would average to the same rings
    core::Image mean;
    for (int frame = 0; frame < job.accumulate; ++frame) {
        settings.jitterFrame = unsigned(frame);
        core::addToMean(mean, drawFrame(settings), frame);
    }
    return mean;
}

}  // namespace

core::Image renderFrame(const RenderJob& job, core::ViewFrame frame) {
    FrameRenderer renderer(job.renderer, job.threads, frame.fullSize.x, frame.fullSize.y);
    return averageFrames(job, [&](const core::RenderSettings& settings) {
        frame.settings = settings;
        renderer.draw(frame);
        return renderer.picture();
    });
}

core::ViewFrame volumeFrame(const RenderJob& job, std::shared_ptr<const core::Volume> volume,
                            const core::TransferFunction& transferFunction,
                            std::optional<core::ValueDomain> domain) {
    core::NodeId node = core::kNoNode;
    core::Scene scene = core::volumeAloneScene(*volume, node);
    const core::ValueDomain used = domain.value_or(core::defaultValueDomain(*volume));
    return core::stillFrame(std::move(scene), node,
                            core::stillVolume(std::move(volume), job.settings), transferFunction,
                            used, job.settings, core::orbitView(job.camera, job.width, job.height));
}

core::Image renderImage(const RenderJob& job, const core::Volume& volume,
                        const core::TransferFunction& transferFunction,
                        std::optional<core::ValueDomain> domain) {
    // Borrowed for the call: the frame holds the volume as the application's document does.
    const std::shared_ptr<const core::Volume> borrowed(&volume, [](const core::Volume*) {});
    return renderFrame(job, volumeFrame(job, borrowed, transferFunction, domain));
}

namespace {

// The picture of the frame with the job's renderer; where no OpenGL 3.3 context can be made,
// the fast CPU renderer's, and one line on `notes` says so.
core::Image renderOrFallBack(const RenderJob& job, const core::ViewFrame& frame,
                             std::ostream& notes) {
    try {
        return renderFrame(job, frame);
    } catch (const render::NoOpenGlContext& e) {
        // The same picture within 40 dB (the GL tests' bound), rather than none; the fast one,
        // since a machine without OpenGL 3.3 is where speed matters.
        notes << "voxscope: " << e.what() << "; rendered with the fast CPU renderer instead\n";
        RenderJob onCpu = job;
        onCpu.renderer = Renderer::Cpu;
        return renderFrame(onCpu, frame);
    }
}

}  // namespace

void runRender(const RenderOptions& options, const std::string& outputPng, std::ostream& notes) {
    if (options.scene.empty() == options.source.empty()) {
        throw core::InputError(
            std::string("render: expected a volume FILE or --scene S.json, found ") +
            (options.scene.empty() ? "neither" : "both"));
    }
    RenderJob job = makeRenderJob(options);
    std::shared_ptr<const core::Volume> volume;
    core::ViewFrame frame;
    TransferLook look;
    if (!options.scene.empty()) {
        frame = sceneFrame(options, job);
        volume = frame.volume.volume;
        look = {frame.transferFunction, frame.valueDomain.value_or(core::ValueDomain{})};
    } else {
        volume =
            std::make_shared<const core::Volume>(core::openVolume(options.source, options.series));
        look = loadTransferFunction(options, *volume, job);
        frame = volumeFrame(job, volume, look.function, look.domain);
    }
    core::Image image = renderOrFallBack(job, frame, notes);
    for (glm::vec4& pixel : image.pixels) {
        pixel.a = 1.0f;  // the picture is composited over an opaque background
    }
    if (options.legend && volume) {
        core::drawColourLegend(image, look.function,
                               core::dataRangeOf(look.domain, volume->units()),
                               core::unitName(*volume));
    }
    core::writePng(outputPng, image);
}

}  // namespace voxscope::cli
