#include "render/offscreen_target.h"

#include <algorithm>
#include <vector>

#include "core/base/input_error.h"

namespace voxscope::render {

OffscreenTarget::OffscreenTarget(int width, int height)
    : m_width(width),
      m_height(height),
      m_colour(createTexture()),
      m_depth(createRenderbuffer()),
      m_framebuffer(createFramebuffer()) {
    GLint maxSize = 0, maxTextureSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
    maxSize = std::min(maxSize, maxTextureSize);
    if (width > maxSize || height > maxSize) {
        throw core::InputError(
            "image size: expected at most " + std::to_string(maxSize) +
            " pixels a side (GL_MAX_RENDERBUFFER_SIZE, GL_MAX_TEXTURE_SIZE), found " +
            std::to_string(width) + "x" + std::to_string(height));
    }
    glBindTexture(GL_TEXTURE_2D, m_colour.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    // One level: without this the texture is incomplete for image load/store.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, m_depth.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_colour.id(), 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth.id());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw core::InputError(
            "OpenGL: expected a complete offscreen framebuffer, found it "
            "incomplete");
    }
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
    glViewport(0, 0, m_width, m_height);
}

core::Image OffscreenTarget::readColour() const {
    std::vector<unsigned char> rgba(std::size_t(m_width) * m_height * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_framebuffer.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    core::Image image(m_width, m_height);
    for (int row = 0; row < m_height; ++row) {
        const int glRow = m_height - 1 - row;  // GL's row 0 is the bottom one
        for (int column = 0; column < m_width; ++column) {
            const unsigned char* p = &rgba[(std::size_t(glRow) * m_width + column) * 4];
            image.at(column, row) = glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
        }
    }
    return image;
}

}  // namespace voxscope::render
