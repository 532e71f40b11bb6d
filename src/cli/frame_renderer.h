#pragma once

#include <memory>
#include <string>

#include "cli/render_options.h"
#include "core/base/image.h"
#include "core/scene/view_frame.h"

namespace voxscope::render {
class OffscreenView;
}

namespace voxscope::cli {

/// The one place the commands draw (render, bench): a core::ViewFrame through the renderers of
/// the application's views, offscreen. gpu: render::OffscreenView (a headless OpenGL context
/// and the views' ViewRenderer); cpu and reference: core::drawViewOnCpu with the fast caster or
/// the CPU reference.
class FrameRenderer {
public:
    /// Frames of width x height pixels. Throws render::NoOpenGlContext for the GPU without
    /// OpenGL 3.3.
    FrameRenderer(Renderer renderer, int threads, int width, int height);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// Uploads the frame's volume and transfer function where they go to a GPU, and returns once
    /// they are there (what bench times as the upload); draw does it otherwise.
    void upload(const core::ViewFrame& frame);
    /// Draws the frame and returns once it is finished, on the GPU too. Throws
    /// core::InputError where the volume cannot be drawn.
    void draw(const core::ViewFrame& frame);
    /// The last frame, row 0 at the top: rgb composited over the background; alpha the
    /// volume's own opacity on the CPU renderers, 1 on the GPU (the application's target).
    core::Image picture() const;
    /// GL_RENDERER, or "none" for the CPU renderers.
    std::string glRenderer() const;

private:
    Renderer m_renderer;
    int m_threads;
    std::unique_ptr<render::OffscreenView> m_gpu;
    core::Image m_cpuPicture;
};

}  // namespace voxscope::cli
