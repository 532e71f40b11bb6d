#pragma once

#include "render/gl_object.h"

namespace voxscope::render {

/// A viewport's own colour and depth textures. The opaque scene is drawn with both attached;
/// the ray marcher then blends into the colour with the depth detached (so that it can sample
/// the depth as a texture, which a window's depth renderbuffer is not), and the picture is
/// copied to the window's framebuffer. Every method needs the owning context current.
class SceneFrame {
public:
    /// (Re)creates the textures when the size changes.
    void resize(int width, int height);
    void bindForScene() const;
    void bindForVolume() const;
    GLuint depthTexture() const { return m_depth.id(); }
    GLuint colourTexture() const { return m_colour.id(); }
    /// Copies the colour to `framebuffer` (the widget's) of width x height pixels, scaling
    /// with linear filtering when the frame is smaller (a reduced-resolution frame).
    void copyTo(GLuint framebuffer, int width, int height) const;
    /// Copies rows [firstRow, endRow) (OpenGL's, from the bottom) to the same rows of
    /// `framebuffer`, which is this frame's size.
    void copyRowsTo(GLuint framebuffer, int firstRow, int endRow) const;
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    int m_width = 0, m_height = 0;
    Texture m_colour, m_depth;
    Framebuffer m_sceneTarget, m_volumeTarget;
};

}  // namespace voxscope::render
