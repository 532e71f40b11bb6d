#pragma once

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// Ctrl + click on the volume in a 3D picture: a transfer-function peak at the value its ray
/// shows most (SceneDocument::valueShownAlong), the next frame timed from the click. A click
/// whose ray misses the volume is left to the others.
class PeakPick final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext&, const QMouseEvent&) override { return true; }
};

}  // namespace voxscope::ui
