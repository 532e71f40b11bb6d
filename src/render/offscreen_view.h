#pragma once

#include <memory>
#include <string>

#include "core/base/image.h"
#include "core/scene/view_frame.h"
#include "render/headless_context.h"
#include "render/offscreen_target.h"

namespace voxscope::render {

class SharedVolume;
class ViewRenderer;

/// The application's view renderer without a window: a headless context of its own, the GPU
/// copy of the volume and a ViewRenderer drawing into an offscreen target, so that the commands
/// draw a core::ViewFrame exactly as a 3D view of the application does.
class OffscreenView {
public:
    /// width x height: the frames' fullSize. Throws NoOpenGlContext without OpenGL 3.3, and
    /// core::InputError for a size over the GPU's limits.
    OffscreenView(int width, int height);
    ~OffscreenView();
    OffscreenView(const OffscreenView&) = delete;
    OffscreenView& operator=(const OffscreenView&) = delete;

    /// Uploads the frame's volume and transfer function (what draw would upload first), and
    /// returns once the GPU has them. Throws core::InputError where the volume does not fit.
    void upload(const core::ViewFrame& frame);
    /// Draws the frame and returns once the GPU has finished it. Throws core::InputError with
    /// the reason when the volume cannot be drawn (a compute pipeline without OpenGL 4.3).
    void draw(const core::ViewFrame& frame);
    /// The last frame, row 0 at the top; the picture is opaque (alpha 1).
    core::Image read() const { return m_target.readColour(); }

    std::string glRenderer() const { return m_context.renderer(); }

private:
    HeadlessContext m_context;  // first: everything below needs it current
    OffscreenTarget m_target;
    std::shared_ptr<SharedVolume> m_volume;
    std::unique_ptr<ViewRenderer> m_renderer;
};

}  // namespace voxscope::render
