#include "render/headless_volume_renderer.h"

namespace voxscope::render {

HeadlessVolumeRenderer::HeadlessVolumeRenderer(int width, int height) : m_target(width, height) {}

void HeadlessVolumeRenderer::upload(const core::Volume& volume,
                                    const core::TransferFunction& transferFunction,
                                    bool gradients) {
    m_renderer.textures().setVolume(volume);
    if (gradients) {
        m_renderer.textures().prepareGradients(volume);
    }
    m_renderer.textures().setTransferFunction(transferFunction);
}

void HeadlessVolumeRenderer::draw(const core::OrbitCamera& camera,
                                  const core::RenderSettings& settings,
                                  const glm::mat4& worldFromLocal, GLuint sceneDepthTexture) {
    m_target.bind();
    const glm::vec3 background = settings.background;
    glClearColor(background.r, background.g, background.b, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    VolumeView view;
    view.view = camera.viewMatrix();
    view.projection = camera.projectionMatrix(float(m_target.width()) / float(m_target.height()));
    view.viewport = {0, 0, m_target.width(), m_target.height()};
    view.worldFromLocal = worldFromLocal;
    view.sceneDepthTexture = sceneDepthTexture;
    view.colourTexture = m_target.colourTexture();
    m_renderer.draw(view, settings);
}

void HeadlessVolumeRenderer::finish() const { glFinish(); }

}  // namespace voxscope::render
