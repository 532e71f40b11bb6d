#include "render/gl_state_scope.h"

namespace voxscope::render {

namespace {

void setEnabled(GLenum capability, GLboolean enabled) {
    if (enabled) {
        glEnable(capability);
    } else {
        glDisable(capability);
    }
}

}  // namespace

GlStateScope::GlStateScope()
    : m_blend(glIsEnabled(GL_BLEND)),
      m_depthTest(glIsEnabled(GL_DEPTH_TEST)),
      m_cullFace(glIsEnabled(GL_CULL_FACE)) {
    glGetBooleanv(GL_DEPTH_WRITEMASK, &m_depthMask);
    glGetIntegerv(GL_BLEND_SRC_RGB, &m_blendSrcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &m_blendDstRgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &m_blendSrcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &m_blendDstAlpha);
    glGetIntegerv(GL_CULL_FACE_MODE, &m_cullFaceMode);
    glGetIntegerv(GL_FRONT_FACE, &m_frontFace);
}

GlStateScope::~GlStateScope() {
    setEnabled(GL_BLEND, m_blend);
    setEnabled(GL_DEPTH_TEST, m_depthTest);
    setEnabled(GL_CULL_FACE, m_cullFace);
    glDepthMask(m_depthMask);
    glBlendFuncSeparate(GLenum(m_blendSrcRgb), GLenum(m_blendDstRgb), GLenum(m_blendSrcAlpha),
                        GLenum(m_blendDstAlpha));
    glCullFace(GLenum(m_cullFaceMode));
    glFrontFace(GLenum(m_frontFace));
}

}  // namespace voxscope::render
