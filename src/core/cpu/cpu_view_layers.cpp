#include "core/cpu/cpu_view_layers.h"

#include "core/cpu/cpu_rasterizer.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"

namespace voxscope::core {

namespace {

class CpuViewLayers final : public ViewLayers {
public:
    CpuViewLayers(CpuMarcher marcher, int threads) : m_marcher(marcher), m_threads(threads) {}

    void drawOpaqueScene(const ViewFrame& frame) override {
        const glm::ivec2 size = frame.drawSize();
        m_raster = rasterizeScene(frame.scene, frame.view, frame.projection, frame.orthographic,
                                  frame.selected, size.x, size.y, frame.background);
    }

    void drawVolumeOverScene(const ViewFrame& frame) override {
        const Volume& volume = *frame.volume.volume;
        VolumeScene volumeScene{volume, frame.transferFunction,
                                frame.valueDomain.value_or(defaultValueDomain(volume)),
                                frame.scene.worldMatrix(frame.volumeNode)};
        volumeScene.bricks =
            frame.settings.emptySpaceSkipping ? frame.volume.bricks.get() : nullptr;
        volumeScene.gradients = frame.volume.gradients.get();
        RenderSettings used = frame.settings;
        if (!frame.volume.gradients) {
            // Without precomputed gradients (too large a volume for them), central differences
            // on the fly, as on the GPU: renderFast would otherwise make them for every frame.
            used.gradients = Gradients::OnTheFly;
        }
        const glm::ivec2 size = frame.drawSize();
        const OpaqueLayer under{m_raster.colour, m_raster.depth};
        m_withVolume = m_marcher == CpuMarcher::Fast
                           ? renderFast(volumeScene, frame.view, frame.projection, used, size.x,
                                        size.y, m_threads, &under)
                           : renderCpu(volumeScene, frame.view, frame.projection, used, size.x,
                                       size.y, m_threads, &under);
    }

    /// The last layer drawn.
    Image takePicture() {
        return std::move(m_withVolume.pixels.empty() ? m_raster.colour : m_withVolume);
    }

private:
    CpuMarcher m_marcher;
    int m_threads;
    RasterFrame m_raster;
    Image m_withVolume;  // empty until the volume is drawn
};

}  // namespace

Image drawViewOnCpu(const ViewFrame& frame, CpuMarcher marcher, int threads) {
    CpuViewLayers layers(marcher, threads);
    composeView(layers, frame);
    return layers.takePicture();
}

}  // namespace voxscope::core
