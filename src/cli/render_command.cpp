#include "cli/render_command.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <optional>

#include "core/base/input_error.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/io/slicer_presets.h"
#include "core/io/transfer_function_io.h"
#include "core/io/volume_source.h"
#include "core/scene/patient_placement.h"
#include "core/transfer/auto_transfer.h"
#include "core/transfer/colour_legend.h"
#include "core/volume/brick_grid.h"
#include "core/volume/histogram.h"
#include "render/headless_context.h"
#include "render/headless_volume_renderer.h"

namespace voxscope::cli {

namespace {

bool isSlicerPresetFile(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension == ".xml";
}

void applySlicerShading(const core::SlicerShading& shading, bool shadingGiven,
                        core::RenderSettings& settings) {
    if (!shadingGiven) {
        settings.shading = shading.shade;
    }
    settings.phong = {.ambient = float(shading.ambient),
                      .diffuse = float(shading.diffuse),
                      .specular = float(shading.specular),
                      .shininess = float(shading.specularPower)};
}

}  // namespace

namespace {

core::ValueDomain domainOf(const core::TransferRangeChoice& choice, const core::Volume& volume) {
    return choice.range ? core::domainForDataRange(*choice.range, volume.units())
                        : core::defaultValueDomain(volume);
}

}  // namespace

TransferLook loadTransferFunction(const RenderOptions& options, const core::Volume& volume,
                                  RenderJob& job) {
    const std::string& file = options.transferFunctionFile;
    if ((file.empty() || file == "auto") && !options.preset.empty()) {
        std::string message = "--preset: expected --tf FILE (a file of presets) with it, found ";
        message.append(file.empty() ? "no --tf" : "--tf auto");
        throw core::InputError(message);
    }
    const core::TransferRangeChoice choice = core::parseTransferRange(options.transferRange);
    if ((file.empty() || file == "auto") && choice.fromFile) {
        throw core::InputError(
            "--tf-range: expected --tf FILE with `file` (a preset's own x values), found " +
            std::string(file.empty() ? "no --tf" : "--tf auto"));
    }
    const core::ValueDomain domain = domainOf(choice, volume);
    if (file.empty()) {
        return {core::TransferFunction(), domain};
    }
    if (file == "auto") {
        return {core::automaticTransferFunction(core::computeHistogram(volume, domain)), domain};
    }
    if (isSlicerPresetFile(file)) {
        const core::SlicerVolumeProperty preset = core::readSlicerPreset(file, options.preset);
        applySlicerShading(preset.shading, options.shadingGiven, job.settings);
        if (options.gradientOpacity != "off") {
            job.settings.gradientOpacity = core::slicerGradientOpacity(preset);
        }
        // In data units whatever the range: `file` and the default both sample it over the
        // volume's range, LO,HI over that range.
        return {core::sampleSlicerPreset(preset, domain, volume.units()), domain};
    }
    if (choice.fromFile) {
        const core::NamedTransferFunction read =
            core::readTransferFunction(file, options.preset, core::PresetX::DataUnits);
        return {read.function, core::domainForDataRange(read.fileRange, volume.units())};
    }
    return {core::readTransferFunction(file, options.preset).function, domain};
}

namespace {

// Draws job.accumulate frames, frame k with RenderSettings::jitterFrame k, and returns their
// average (one plain frame when accumulate is 1). One set-up for all of them: the GPU context
// and upload, or the CPU's brick grid.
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

core::Image renderImage(const RenderJob& job, const core::Volume& volume,
                        const core::TransferFunction& transferFunction,
                        std::optional<core::ValueDomain> domain) {
    const core::ValueDomain used = domain.value_or(core::defaultValueDomain(volume));
    // A patient volume stands in section 5's world axes; raw files keep the identity.
    const glm::mat4 worldFromLocal = core::patientNodeTransform(volume).matrix();
    if (job.renderer != Renderer::Gpu) {
        core::VolumeScene scene{volume, transferFunction, used, worldFromLocal};
        const std::optional<core::BrickGrid> bricks =
            job.settings.emptySpaceSkipping ? std::optional<core::BrickGrid>(volume) : std::nullopt;
        scene.bricks = bricks ? &*bricks : nullptr;
        return averageFrames(job, [&](const core::RenderSettings& settings) {
            return job.renderer == Renderer::Cpu
                       ? core::renderFast(scene, job.camera, settings, job.width, job.height,
                                          job.threads)
                       : core::renderCpu(scene, job.camera, settings, job.width, job.height,
                                         job.threads);
        });
    }
    render::HeadlessVolumeRenderer gpu(job.width, job.height);
    gpu.upload(volume, transferFunction, core::readsPrecomputedGradients(job.settings));
    gpu.setValueDomain(used);
    return averageFrames(job, [&](const core::RenderSettings& settings) {
        gpu.draw(job.camera, settings, worldFromLocal);
        return gpu.read();
    });
}

void runRender(const RenderOptions& options, const std::string& outputPng, std::ostream& notes) {
    RenderJob job = makeRenderJob(options);
    const core::Volume volume = core::openVolume(options.source, options.series);
    const TransferLook look = loadTransferFunction(options, volume, job);
    core::Image image;
    try {
        image = renderImage(job, volume, look.function, look.domain);
    } catch (const render::NoOpenGlContext& e) {
        // The same picture within 40 dB (the GL tests' bound), rather than none; the fast one,
        // since a machine without OpenGL 3.3 is where speed matters.
        notes << "voxscope: " << e.what() << "; rendered with the fast CPU renderer instead\n";
        RenderJob onCpu = job;
        onCpu.renderer = Renderer::Cpu;
        image = renderImage(onCpu, volume, look.function, look.domain);
    }
    for (glm::vec4& pixel : image.pixels) {
        pixel.a = 1.0f;  // the picture is composited over an opaque background
    }
    if (options.legend) {
        core::drawColourLegend(image, look.function, core::dataRangeOf(look.domain, volume.units()),
                               core::unitName(volume));
    }
    core::writePng(outputPng, image);
}

}  // namespace voxscope::cli
