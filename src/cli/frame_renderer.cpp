#include "cli/frame_renderer.h"

#include "core/cpu/cpu_view_layers.h"
#include "render/offscreen_view.h"

namespace voxscope::cli {

FrameRenderer::FrameRenderer(Renderer renderer, int threads, int width, int height)
    : m_renderer(renderer), m_threads(threads) {
    if (renderer == Renderer::Gpu) {
        m_gpu = std::make_unique<render::OffscreenView>(width, height);
    }
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::upload(const core::ViewFrame& frame) {
    if (m_gpu) {
        m_gpu->upload(frame);
    }
}

void FrameRenderer::draw(const core::ViewFrame& frame) {
    if (m_gpu) {
        m_gpu->draw(frame);
        return;
    }
    m_cpuPicture = core::drawViewOnCpu(
        frame, m_renderer == Renderer::Cpu ? core::CpuMarcher::Fast : core::CpuMarcher::Reference,
        m_threads);
}

core::Image FrameRenderer::picture() const { return m_gpu ? m_gpu->read() : m_cpuPicture; }

std::string FrameRenderer::glRenderer() const { return m_gpu ? m_gpu->glRenderer() : "none"; }

}  // namespace voxscope::cli
