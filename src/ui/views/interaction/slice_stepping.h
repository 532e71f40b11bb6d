#pragma once

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// Over a slice, the wheel and Page Up / Page Down (or the arrows up and down) step a slice.
class SliceStepping final : public ViewInteraction {
public:
    bool wheel(const ViewContext& context, const QWheelEvent& event) override;
    bool takesKey(const ViewContext& context, const QKeyEvent& event) const override;
    bool key(const ViewContext& context, const QKeyEvent& event) override;
};

}  // namespace voxscope::ui
