#include "render/view_renderer.h"

#include <algorithm>
#include <chrono>

#include "core/base/input_error.h"
#include "render/frame.h"
#include "render/frame_average.h"
#include "render/gl_object.h"
#include "render/scene_frame.h"
#include "render/scene_renderer.h"
#include "render/shared_volume.h"
#include "render/volume_renderer.h"

namespace voxscope::render {

namespace {

// The first band of a frame, before any has been timed.
constexpr int kFirstBandRows = 16;
constexpr int kMinBandRows = 4;

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// Bands cut the fragment pipeline's passes with the scissor; the compute pipeline marches every
// pixel whatever the scissor says, and a frame without a volume is quick anyway.
bool drawnInBands(const core::ViewFrame& frame) {
    return frame.bandMs > 0.0 && frame.scale == 1.0f && frame.drawsVolume() &&
           frame.settings.pipeline == core::Pipeline::Fragment;
}

}  // namespace

ViewRenderer::ViewRenderer(std::shared_ptr<SharedVolume> volume)
    : m_volume(std::move(volume)),
      m_sceneRenderer(std::make_unique<SceneRenderer>()),
      // Shares ownership of the whole SharedVolume, so the textures live as long as it does.
      m_volumeRenderer(std::make_unique<VolumeRenderer>(
          std::shared_ptr<VolumeTextures>(m_volume, &m_volume->textures()))),
      m_frame(std::make_unique<SceneFrame>()),
      m_bandFrame(std::make_unique<SceneFrame>()),
      m_average(std::make_unique<FrameAverage>()) {}

ViewRenderer::~ViewRenderer() = default;

std::string ViewRenderer::draw(const core::ViewFrame& frame, unsigned targetFramebuffer,
                               glm::ivec2 targetSize, bool nextBand) {
    if (nextBand && m_bands) {
        drawNextBand(targetFramebuffer, targetSize);
        waitForGpu();
        return m_volumeMessage;
    }
    m_bands.reset();  // a new frame replaces one half drawn
    // First, with or without a volume to draw: a volume closed since the last frame lets go of
    // its GPU copy here.
    const std::string uploadError = m_volume->update(frame);
    m_volumeMessage = frame.drawsVolume() ? uploadError : std::string();
    if (drawnInBands(frame) && m_volumeMessage.empty()) {
        m_bands = Bands{frame};
        const glm::ivec2 size = frame.drawSize();
        m_bandFrame->resize(size.x, size.y);
        drawNextBand(targetFramebuffer, targetSize);
    } else {
        drawWhole(frame, targetFramebuffer, targetSize);
    }
    waitForGpu();
    return m_volumeMessage;
}

void ViewRenderer::drawWhole(const core::ViewFrame& frame, unsigned targetFramebuffer,
                             glm::ivec2 targetSize) {
    const glm::ivec2 size = frame.drawSize();
    m_frame->resize(size.x, size.y);
    m_drawing = m_frame.get();
    m_bandFirstRow = 0;
    m_bandEndRow = size.y;
    core::composeView(*this, frame);
    showFinished(frame, *m_frame, targetFramebuffer, targetSize);
}

void ViewRenderer::showFinished(const core::ViewFrame& frame, const SceneFrame& drawn,
                                unsigned targetFramebuffer, glm::ivec2 targetSize) {
    if (frame.scale == 1.0f) {
        // Every full frame goes into the average, the first of a still view too: whether
        // refinement follows is known only later.
        m_average->add(drawn.colourTexture(), drawn.width(), drawn.height(), frame.framesBefore);
        m_average->copyTo(targetFramebuffer, targetSize.x, targetSize.y);
        m_shown = Shown::Average;
    } else {
        drawn.copyTo(targetFramebuffer, targetSize.x, targetSize.y);
        m_shown = Shown::Reduced;
    }
}

void ViewRenderer::drawNextBand(unsigned targetFramebuffer, glm::ivec2 targetSize) {
    Bands& bands = *m_bands;
    const core::ViewFrame& frame = bands.frame;
    const int height = m_bandFrame->height();
    const int rows = bands.msPerRow > 0.0
                         ? std::clamp(int(frame.bandMs / bands.msPerRow), kMinBandRows, height)
                         : kFirstBandRows;
    const int firstFromTop = bands.doneRows;
    const int endFromTop = std::min(height, firstFromTop + rows);
    // OpenGL counts rows from the bottom.
    m_bandFirstRow = height - endFromTop;
    m_bandEndRow = height - firstFromTop;
    m_drawing = m_bandFrame.get();
    const auto start = std::chrono::steady_clock::now();
    if (firstFromTop == 0) {
        core::composeView(*this, frame);  // the whole scene, and the volume's first band
    } else {
        drawVolumeOverScene(frame);
    }
    waitForGpu();
    const double ms = millisecondsSince(start);
    bands.msPerRow = ms / double(endFromTop - firstFromTop);
    bands.doneRows = endFromTop;

    if (bands.doneRows == height) {
        const core::ViewFrame finished = std::move(bands.frame);
        m_bands.reset();
        showFinished(finished, *m_bandFrame, targetFramebuffer, targetSize);
        return;
    }
    // The picture so far: what was shown last, and over it (unless the frame only refines the
    // average) the rows drawn of this one.
    switch (m_shown) {
        case Shown::Reduced:
            m_frame->copyTo(targetFramebuffer, targetSize.x, targetSize.y);
            break;
        case Shown::Average:
            m_average->copyTo(targetFramebuffer, targetSize.x, targetSize.y);
            break;
        case Shown::Nothing:
            glBindFramebuffer(GL_FRAMEBUFFER, targetFramebuffer);
            glViewport(0, 0, targetSize.x, targetSize.y);
            clearFrame(frame.background);
            break;
    }
    if (frame.framesBefore == 0 && targetSize == glm::ivec2(m_bandFrame->width(), height)) {
        m_bandFrame->copyRowsTo(targetFramebuffer, height - bands.doneRows, height);
    }
}

void ViewRenderer::drawOpaqueScene(const core::ViewFrame& frame) {
    m_drawing->bindForScene();
    clearFrame(frame.background);
    m_sceneRenderer->draw(frame.scene, frame.view, frame.projection, frame.orthographic,
                          frame.selected);
}

void ViewRenderer::drawVolumeOverScene(const core::ViewFrame& frame) {
    if (!m_volumeMessage.empty()) {
        return;  // the volume could not be uploaded
    }
    m_drawing->bindForVolume();
    VolumeView view;
    view.view = frame.view;
    view.projection = frame.projection;
    view.worldFromLocal = frame.scene.worldMatrix(frame.volumeNode);
    view.viewport = {0, 0, m_drawing->width(), m_drawing->height()};
    view.sceneDepthTexture = m_drawing->depthTexture();
    view.colourTexture = m_drawing->colourTexture();  // the compute pipeline's image
    // Only this band's rows (all of them for a frame drawn whole).
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, m_bandFirstRow, m_drawing->width(), m_bandEndRow - m_bandFirstRow);
    try {
        m_volumeRenderer->draw(view, frame.settings);
    } catch (const core::InputError& e) {
        m_volumeMessage = e.what();  // the scene still draws
    }
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace voxscope::render
