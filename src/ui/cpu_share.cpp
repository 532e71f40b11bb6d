#include "ui/cpu_share.h"

#include "core/cpu/cpu_rasterizer.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "ui/scene_document.h"

namespace voxscope::ui {

core::Image CpuViewJob::draw() const {
    core::RasterFrame frame = core::rasterizeScene(scene, view, projection, orthographic, selected,
                                                   width, height, background);
    if (!volume || volumeNode == core::kNoNode || !scene.contains(volumeNode)) {
        return std::move(frame.colour);
    }
    core::VolumeScene volumeScene{*volume, transferFunction, core::defaultValueDomain(*volume),
                                  scene.worldMatrix(volumeNode)};
    volumeScene.bricks = settings.emptySpaceSkipping ? bricks.get() : nullptr;
    volumeScene.gradients = gradients.get();
    core::RenderSettings used = settings;
    if (!gradients) {
        // Without precomputed gradients (too large a volume for them), central differences on
        // the fly, as on the GPU: renderCpu would otherwise make them for every frame.
        used.gradients = core::Gradients::OnTheFly;
    }
    const core::OpaqueLayer under{frame.colour, frame.depth};
    return core::renderCpu(volumeScene, view, projection, used, width, height, 0, &under);
}

CpuViewJob CpuShare::job(const SceneDocument& document, const glm::mat4& view,
                         const glm::mat4& projection, bool orthographic, int width, int height,
                         glm::vec3 background) {
    const LoadedVolume& loaded = document.loadedVolume();
    if (m_volumeVersion != document.volumeVersion()) {
        m_volumeVersion = document.volumeVersion();
        // A closed volume lets go of its bricks; a new one gets its own (as VolumeTextures
        // makes them for the GPU when the volume arrives).
        m_bricks =
            loaded.volume ? std::make_shared<const core::BrickGrid>(*loaded.volume) : nullptr;
    }
    CpuViewJob job;
    job.scene = document.scene();
    job.selected = document.selected();
    job.volumeNode = document.volumeNode();
    job.volume = loaded.volume;
    job.gradients = loaded.gradients;
    job.bricks = m_bricks;
    job.transferFunction = document.transferFunction();
    job.settings = document.renderSettings();
    job.view = view;
    job.projection = projection;
    job.orthographic = orthographic;
    job.width = width;
    job.height = height;
    job.background = background;
    return job;
}

}  // namespace voxscope::ui
