#include "render/frame_average.h"

#include "render/gl_state_scope.h"
#include "render/shader_program.h"

namespace voxscope::render {

FrameAverage::FrameAverage()
    : m_program(buildProgram("frame_average.vert", "frame_average.frag")),
      m_noVertices(createVertexArray()) {}

void FrameAverage::resize(int width, int height) {
    if (width == m_width && height == m_height && m_average) {
        return;
    }
    m_width = width;
    m_height = height;
    m_average = createTexture();
    glBindTexture(GL_TEXTURE_2D, m_average.id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    m_target = createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, m_target.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_average.id(), 0);
}

void FrameAverage::add(GLuint colourTexture, int width, int height, unsigned framesBefore) {
    if (width != m_width || height != m_height) {
        framesBefore = 0;  // an average of frames of another size is no start
    }
    if (framesBefore == 0) {
        resize(width, height);
    }
    const GlStateScope keep;
    glBindFramebuffer(GL_FRAMEBUFFER, m_target.id());
    glViewport(0, 0, m_width, m_height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    // average' = average + (frame - average) / (n + 1): blending with a constant alpha of
    // 1 / (n + 1) is exactly that, and n = 0 overwrites.
    glEnable(GL_BLEND);
    glBlendColor(0.0f, 0.0f, 0.0f, 1.0f / float(framesBefore + 1));
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    glUseProgram(m_program.id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colourTexture);
    glUniform1i(glGetUniformLocation(m_program.id(), "frame"), 0);
    glBindVertexArray(m_noVertices.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
}

void FrameAverage::copyTo(GLuint framebuffer, int width, int height) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_target.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
}

}  // namespace voxscope::render
