#pragma once

#include "core/base/image.h"
#include "render/gl_object.h"

namespace voxscope::render {

/// A framebuffer of width x height RGBA8 colour and 24-bit depth, for rendering without a
/// window. Needs a current context for its whole life.
class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);

    /// Binds the framebuffer and sets the viewport to all of it.
    void bind() const;
    /// The colour buffer, row 0 at the top (PNG order). Waits for the GPU.
    core::Image readColour() const;

    /// The framebuffer's GL name, for drawing that binds it itself.
    GLuint framebuffer() const { return m_framebuffer.id(); }
    /// The RGBA8 colour texture (the compute pipeline writes it as an image).
    GLuint colourTexture() const { return m_colour.id(); }
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    int m_width, m_height;
    Texture m_colour;
    Renderbuffer m_depth;
    Framebuffer m_framebuffer;
};

}  // namespace voxscope::render
