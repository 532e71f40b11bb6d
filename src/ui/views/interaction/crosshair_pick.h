#pragma once

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// Shift + click in the perspective view while slice views show the volume: the crosshair to
/// where the ray first sees the volume, as picking finds it (the slices step there). A ray that
/// sees none is left to the others.
class CrosshairPick final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext&, const QMouseEvent&) override { return true; }
};

}  // namespace voxscope::ui
