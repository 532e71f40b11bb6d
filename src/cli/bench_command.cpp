#include "cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <vector>

#include "cli/render_command.h"
#include "core/base/input_error.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/io/volume_source.h"
#include "core/scene/patient_placement.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "render/headless_volume_renderer.h"

namespace voxscope::cli {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

nlohmann::json summary(const std::vector<double>& times) {
    return {{"median", median(times)},
            {"mean", std::accumulate(times.begin(), times.end(), 0.0) / double(times.size())},
            {"min", *std::min_element(times.begin(), times.end())},
            {"max", *std::max_element(times.begin(), times.end())}};
}

}  // namespace

void runBench(const RenderOptions& options, int frames, std::ostream& out) {
    if (frames < 1 || frames > 100000) {
        throw core::InputError("--frames: expected a count from 1 to 100000, found " +
                               std::to_string(frames));
    }
    RenderJob job = makeRenderJob(options);

    auto start = Clock::now();
    const core::Volume volume = core::openVolume(options.source, options.series);
    const double loadMs = millisecondsSince(start);
    // After the volume: --tf auto and Slicer presets need its histogram, domain and units.
    const TransferLook look = loadTransferFunction(options, volume, job);
    const core::TransferFunction& transferFunction = look.function;

    std::optional<render::HeadlessVolumeRenderer> gpu;
    double uploadMs = 0.0;
    std::function<void(const core::OrbitCamera&)> renderFrame;
    std::optional<core::BrickGrid> bricks;
    std::optional<core::GradientVolume> gradients;
    const glm::mat4 worldFromLocal = core::patientNodeTransform(volume).matrix();
    if (job.renderer != Renderer::Gpu) {
        if (job.settings.emptySpaceSkipping) {
            bricks.emplace(volume);
        }
        if (core::readsPrecomputedGradients(job.settings)) {
            gradients.emplace(volume);
        }
        core::VolumeScene scene{volume, transferFunction, look.domain, worldFromLocal};
        scene.bricks = bricks ? &*bricks : nullptr;
        scene.gradients = gradients ? &*gradients : nullptr;
        renderFrame = [&job, scene](const core::OrbitCamera& camera) {
            if (job.renderer == Renderer::Cpu) {
                core::renderFast(scene, camera, job.settings, job.width, job.height, job.threads);
            } else {
                core::renderCpu(scene, camera, job.settings, job.width, job.height, job.threads);
            }
        };
    } else {
        gpu.emplace(job.width, job.height);
        start = Clock::now();
        gpu->upload(volume, transferFunction, core::readsPrecomputedGradients(job.settings));
        gpu->setValueDomain(look.domain);
        gpu->finish();
        uploadMs = millisecondsSince(start);
        renderFrame = [&](const core::OrbitCamera& camera) {
            gpu->draw(camera, job.settings, worldFromLocal);
            gpu->finish();
        };
    }

    start = Clock::now();
    renderFrame(job.camera);  // the warm-up: shader variants, texture residency, caches
    const double firstFrameMs = millisecondsSince(start);
    std::vector<double> times;
    for (int frame = 0; frame < frames; ++frame) {
        core::OrbitCamera camera = job.camera;
        camera.azimuthDeg += 360.0f * float(frame) / float(frames);
        start = Clock::now();
        renderFrame(camera);
        times.push_back(millisecondsSince(start));
    }

    const std::uint64_t samples =
        core::samplesWithoutLeaps(volume, job.camera, job.settings, job.width, job.height);
    const nlohmann::json result = {
        {"file", options.source},
        {"renderer", rendererName(job.renderer)},
        {"pipeline", job.renderer != Renderer::Gpu                      ? "none"
                     : job.settings.pipeline == core::Pipeline::Compute ? "compute"
                                                                        : "fragment"},
        {"gl_renderer", gpu ? gpu->glRenderer() : "none"},
        {"size", {job.width, job.height}},
        {"mode", core::renderModeName(job.settings.mode)},
        {"shading", core::shades(job.settings)},
        {"gradient_opacity", core::appliesGradientOpacity(job.settings)},
        {"step", job.settings.stepVoxels},
        {"gradients", core::readsPrecomputedGradients(job.settings) ? "precomputed" : "on-the-fly"},
        {"frames", frames},
        {"threads", job.renderer == Renderer::Gpu ? 0 : job.threads},
        {"first_frame_ms", firstFrameMs},
        {"ms_per_frame", summary(times)},
        // The first frame's samples without leaps or termination, over the median frame time:
        // the fetch rate a marcher without skipping would need (set against the machine's).
        {"samples_per_frame", samples},
        {"gsamples_per_s", double(samples) / (median(times) * 1e6)},
        {"load_ms", loadMs},
        {"upload_ms", uploadMs},
    };
    out << result.dump() << '\n';
}

}  // namespace voxscope::cli
