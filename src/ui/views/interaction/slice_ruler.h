#pragma once

#include <QPointF>

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// Over a slice, a Ctrl + left drag measures a line in mm (drawn with the slice until Escape
/// or another plane); a Ctrl + click (press and release in place) asks for a transfer-function
/// peak at the value under it instead.
class SliceRuler final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool move(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext& context, const QMouseEvent& event) override;
    bool takesKey(const ViewContext& context, const QKeyEvent& event) const override;
    bool key(const ViewContext& context, const QKeyEvent& event) override;

private:
    QPointF m_pressAt;
    glm::dvec2 m_from{0.0};  // slice pixel position of the press
    bool m_moved = false;
    bool m_dragging = false;  // between its press and release: hovering draws nothing
};

}  // namespace voxscope::ui
