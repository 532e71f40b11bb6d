#include "cli/scene_frame_source.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "cli/job_look.h"
#include "core/io/scene_io.h"
#include "core/io/volume_source.h"
#include "core/scene/still_frame.h"
#include "core/transfer/transfer_peaks.h"

namespace voxscope::cli {

namespace {

bool given(const RenderOptions& options, const char* name) {
    return std::find(options.given.begin(), options.given.end(), name) != options.given.end();
}

// The scene's perspective view (its standard one where it has none), with the camera options
// of the command line in place of its own.
core::ViewCamera sceneCamera(const std::vector<core::ViewCamera>& views,
                             const RenderOptions& options, const core::OrbitCamera& typed) {
    const auto perspective = std::find_if(views.begin(), views.end(), [](const auto& view) {
        return view.kind == core::ViewKind::Perspective;
    });
    core::ViewCamera camera = perspective != views.end()
                                  ? *perspective
                                  : core::ViewCamera::standard(core::ViewKind::Perspective);
    core::OrbitCamera& orbit = camera.orbit;
    orbit.azimuthDeg = given(options, "--azimuth") ? typed.azimuthDeg : orbit.azimuthDeg;
    orbit.elevationDeg = given(options, "--elevation") ? typed.elevationDeg : orbit.elevationDeg;
    orbit.distance = given(options, "--distance") ? typed.distance : orbit.distance;
    orbit.fovDeg = given(options, "--fov") ? typed.fovDeg : orbit.fovDeg;
    orbit.orthoHeight = given(options, "--ortho-height") ? typed.orthoHeight : orbit.orthoHeight;
    orbit.projection = given(options, "--projection") ? typed.projection : orbit.projection;
    return camera;
}

core::NodeId firstVolumeNode(const core::Scene& scene) {
    for (const core::NodeId id : scene.depthFirst()) {
        if (scene.node(id).kind == core::NodeKind::Volume) {
            return id;
        }
    }
    return core::kNoNode;
}

bool givesLook(const RenderOptions& options) {
    return given(options, "--tf") || given(options, "--preset") || given(options, "--tf-range");
}

std::string sourceBesideScene(const std::string& source, const std::filesystem::path& scene) {
    if (source.rfind("phantom:", 0) == 0 || std::filesystem::path(source).is_absolute()) {
        return source;
    }
    return (std::filesystem::absolute(scene).parent_path() / source).string();
}

}  // namespace

core::ViewFrame sceneFrame(const RenderOptions& options, RenderJob& job) {
    const std::filesystem::path path = options.scene;
    const core::SceneFileContents document = core::readScene(path);
    const core::ViewCamera camera = sceneCamera(document.views, options, job.camera);
    job.camera = camera.orbit;
    const core::NodeId node = firstVolumeNode(document.scene);
    core::ViewVolume volume;
    core::TransferFunction function;
    core::ValueDomain domain;
    if (document.volume && node != core::kNoNode) {
        const core::VolumeState& state = *document.volume;
        auto data = std::make_shared<const core::Volume>(
            core::openVolume(sourceBesideScene(state.source, path), state.series));
        job.settings = state.settings;
        if (givesLook(options)) {
            const TransferLook look = loadTransferFunction(options, *data, job);
            function = look.function;
            domain = look.domain;
        } else {
            domain = state.transferRange
                         ? core::domainForDataRange(*state.transferRange, data->units())
                         : core::defaultValueDomain(*data);
            function = core::applyPeaks(
                state.transferFunction, state.transferPeaks,
                state.transferRange.value_or(core::dataRangeOf(domain, data->units())));
        }
        volume = core::stillVolume(std::move(data), job.settings);
    }
    const float aspect = float(job.width) / float(job.height);
    const core::StillView view{camera.viewMatrix(),
                               camera.projectionMatrix(aspect),
                               camera.orbit.projection == core::Projection::Orthographic,
                               {job.width, job.height}};
    return core::stillFrame(document.scene, node, std::move(volume), function, domain, job.settings,
                            view);
}

}  // namespace voxscope::cli
