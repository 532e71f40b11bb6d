#include "render/scene_frame.h"

namespace voxscope::render {

namespace {

Texture makeTexture(GLint internalFormat, GLenum format, GLenum type, int width, int height) {
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, format, type, nullptr);
    return texture;
}

}  // namespace

void SceneFrame::resize(int width, int height) {
    if (width == m_width && height == m_height && m_colour) {
        return;
    }
    m_width = width;
    m_height = height;
    m_colour = makeTexture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
    m_depth = makeTexture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, width, height);
    m_sceneTarget = createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, m_sceneTarget.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_colour.id(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m_depth.id(), 0);
    m_volumeTarget = createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, m_volumeTarget.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_colour.id(), 0);
}

void SceneFrame::bindForScene() const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_sceneTarget.id());
    glViewport(0, 0, m_width, m_height);
}

void SceneFrame::bindForVolume() const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_volumeTarget.id());
    glViewport(0, 0, m_width, m_height);
}

void SceneFrame::copyTo(GLuint framebuffer, int width, int height) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_volumeTarget.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    const bool same = width == m_width && height == m_height;
    glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                      same ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
}

void SceneFrame::copyRowsTo(GLuint framebuffer, int firstRow, int endRow) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_volumeTarget.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, firstRow, m_width, endRow, 0, firstRow, m_width, endRow,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, m_width, m_height);
}

}  // namespace voxscope::render
