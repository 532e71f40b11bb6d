#pragma once

#include <epoxy/gl.h>

namespace voxscope::render {

/// Saves the blend, depth, cull and front-face state on construction and restores it on
/// destruction, so a renderer can set what it needs without disturbing whoever draws next (VTK's
/// vtkVolumeStateRAII). Needs a current context for its whole life.
class GlStateScope {
public:
    GlStateScope();
    ~GlStateScope();
    GlStateScope(const GlStateScope&) = delete;
    GlStateScope& operator=(const GlStateScope&) = delete;

private:
    GLboolean m_blend, m_depthTest, m_cullFace, m_depthMask;
    GLint m_blendSrcRgb, m_blendDstRgb, m_blendSrcAlpha, m_blendDstAlpha, m_cullFaceMode,
        m_frontFace;
};

}  // namespace voxscope::render
