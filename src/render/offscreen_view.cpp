#include "render/offscreen_view.h"

#include "core/base/input_error.h"
#include "render/frame.h"
#include "render/shared_volume.h"
#include "render/view_renderer.h"

namespace voxscope::render {

OffscreenView::OffscreenView(int width, int height)
    : m_target(width, height),
      m_volume(std::make_shared<SharedVolume>()),
      m_renderer(std::make_unique<ViewRenderer>(m_volume)) {}

// The GL objects go while the context is still current: members are destroyed in reverse.
OffscreenView::~OffscreenView() = default;

void OffscreenView::upload(const core::ViewFrame& frame) {
    const std::string why = m_volume->update(frame);
    waitForGpu();
    if (!why.empty()) {
        throw core::InputError(why);
    }
}

void OffscreenView::draw(const core::ViewFrame& frame) {
    const std::string why =
        m_renderer->draw(frame, m_target.framebuffer(), {m_target.width(), m_target.height()});
    if (!why.empty()) {
        throw core::InputError(why);
    }
}

}  // namespace voxscope::render
