#pragma once

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// Over a slice, a Shift + left drag (3D Slicer's habit) moves the crosshair with the mouse, and
/// the other slice views step to the slices through it.
class SliceCrosshairDrag final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool move(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext&, const QMouseEvent&) override;

private:
    bool m_dragging = false;  // between its press and release: hovering moves nothing
};

}  // namespace voxscope::ui
