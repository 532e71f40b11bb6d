#pragma once

#include "render/gl_object.h"

namespace voxscope::render {

/// The running average of a still view's frames (progressive refinement: each new frame is
/// jittered differently, and their mean has neither the fixed step's rings nor one frame's
/// noise). Kept in 32-bit floats, so that sixteen 8-bit frames average without rounding each
/// time. Every method needs the owning context current.
class FrameAverage {
public:
    FrameAverage();

    /// Folds the colour texture (width x height, the same size every frame of an average) into
    /// the average of `framesBefore` frames; 0 starts a new average with this frame alone.
    void add(GLuint colourTexture, int width, int height, unsigned framesBefore);
    /// Copies the average to `framebuffer` (width x height pixels, the frames' size).
    void copyTo(GLuint framebuffer, int width, int height) const;

private:
    void resize(int width, int height);

    Program m_program;
    VertexArray m_noVertices;  // core profile draws need a vertex array bound
    int m_width = 0, m_height = 0;
    Texture m_average;
    Framebuffer m_target;
};

}  // namespace voxscope::render
