#include "render/view_renderer.h"

#include "core/base/input_error.h"
#include "render/frame.h"
#include "render/frame_average.h"
#include "render/scene_frame.h"
#include "render/scene_renderer.h"
#include "render/shared_volume.h"
#include "render/volume_renderer.h"

namespace voxscope::render {

ViewRenderer::ViewRenderer(std::shared_ptr<SharedVolume> volume)
    : m_volume(std::move(volume)),
      m_sceneRenderer(std::make_unique<SceneRenderer>()),
      // Shares ownership of the whole SharedVolume, so the textures live as long as it does.
      m_volumeRenderer(std::make_unique<VolumeRenderer>(
          std::shared_ptr<VolumeTextures>(m_volume, &m_volume->textures()))),
      m_frame(std::make_unique<SceneFrame>()),
      m_average(std::make_unique<FrameAverage>()) {}

ViewRenderer::~ViewRenderer() = default;

std::string ViewRenderer::draw(const core::ViewFrame& frame, unsigned targetFramebuffer,
                               glm::ivec2 targetSize) {
    // First, with or without a volume to draw: a volume closed since the last frame lets go of
    // its GPU copy here.
    const std::string uploadError = m_volume->update(frame);
    m_volumeMessage = frame.drawsVolume() ? uploadError : std::string();
    const glm::ivec2 size = frame.drawSize();
    m_frame->resize(size.x, size.y);
    core::composeView(*this, frame);
    if (frame.scale == 1.0f) {
        // Every full frame goes into the average, the first of a still view too: whether
        // refinement follows is known only later.
        m_average->add(m_frame->colourTexture(), size.x, size.y, frame.framesBefore);
        m_average->copyTo(targetFramebuffer, targetSize.x, targetSize.y);
    } else {
        m_frame->copyTo(targetFramebuffer, targetSize.x, targetSize.y);
    }
    waitForGpu();
    return m_volumeMessage;
}

void ViewRenderer::drawOpaqueScene(const core::ViewFrame& frame) {
    m_frame->bindForScene();
    clearFrame(frame.background);
    m_sceneRenderer->draw(frame.scene, frame.view, frame.projection, frame.orthographic,
                          frame.selected);
}

void ViewRenderer::drawVolumeOverScene(const core::ViewFrame& frame) {
    if (!m_volumeMessage.empty()) {
        return;  // the volume could not be uploaded
    }
    m_frame->bindForVolume();
    VolumeView view;
    view.view = frame.view;
    view.projection = frame.projection;
    view.worldFromLocal = frame.scene.worldMatrix(frame.volumeNode);
    view.viewport = {0, 0, m_frame->width(), m_frame->height()};
    view.sceneDepthTexture = m_frame->depthTexture();
    try {
        m_volumeRenderer->draw(view, frame.settings);
    } catch (const core::InputError& e) {
        m_volumeMessage = e.what();  // the scene still draws
    }
}

}  // namespace voxscope::render
