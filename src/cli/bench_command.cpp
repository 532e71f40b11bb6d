#include "cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <vector>

#include "cli/frame_renderer.h"
#include "cli/render_command.h"
#include "core/base/input_error.h"
#include "core/base/voxel_memory.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/io/volume_source.h"
#include "core/scene/still_frame.h"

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

    // Voxel data already held (an in-process caller's volumes) is not this bench's.
    const std::uint64_t voxelBytesBefore = core::voxelBytesHeld();
    core::resetPeakVoxelBytes();
    const Clock::time_point loadStart = Clock::now();
    auto start = loadStart;
    const core::Volume volume = core::openVolume(options.source, options.series);
    const double loadMs = millisecondsSince(start);
    // After the volume: --tf auto and Slicer presets need its histogram, domain and units.
    const TransferLook look = loadTransferFunction(options, volume, job);
    // Borrowed: the volume outlives every frame.
    const std::shared_ptr<const core::Volume> borrowed(&volume, [](const core::Volume*) {});
    core::ViewFrame frame = volumeFrame(job, borrowed, look.function, look.domain);

    FrameRenderer renderer(job.renderer, job.threads, job.width, job.height);
    start = Clock::now();
    renderer.upload(frame);
    const double uploadMs = job.renderer == Renderer::Gpu ? millisecondsSince(start) : 0.0;
    const auto drawFrom = [&](const core::OrbitCamera& camera) {
        const core::StillView view = core::orbitView(camera, job.width, job.height);
        frame.view = view.view;
        frame.projection = view.projection;
        renderer.draw(frame);
    };

    start = Clock::now();
    drawFrom(job.camera);  // the warm-up: shader variants, texture residency, caches
    const double firstFrameMs = millisecondsSince(start);
    const double firstPictureMs = millisecondsSince(loadStart);
    std::vector<double> times;
    for (int frameIndex = 0; frameIndex < frames; ++frameIndex) {
        core::OrbitCamera camera = job.camera;
        camera.azimuthDeg += 360.0f * float(frameIndex) / float(frames);
        start = Clock::now();
        drawFrom(camera);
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
        {"gl_renderer", renderer.glRenderer()},
        {"size", {job.width, job.height}},
        {"mode", core::renderModeName(job.settings.mode)},
        {"shading", core::shades(job.settings)},
        {"gradient_opacity", core::appliesGradientOpacity(job.settings)},
        {"step", job.settings.stepVoxels},
        // What the frames read: core::stillVolume leaves them out for a volume too large.
        {"gradients", frame.volume.gradients ? "precomputed" : "on-the-fly"},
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
        // Contracts section 6: from the start of the load to the end of the first frame.
        {"first_picture_ms", firstPictureMs},
        // Host bytes of voxel data at their peak (core/base/voxel_memory.h): the volume's
        // buffer, its scan's counts and brick ranges, precomputed gradients where made.
        {"peak_voxel_bytes", core::peakVoxelBytes() - voxelBytesBefore},
    };
    out << result.dump() << '\n';
}

}  // namespace voxscope::cli
