#pragma once

#include <QPointF>
#include <optional>

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// The camera: a right drag orbits (perspective) or pans (the 2D views); a middle drag or
/// Shift + right drag pans; the wheel zooms. Over the perspective view, 1, 3 and 7 (with Ctrl
/// the opposite side) look from the front, the left and the top (kLookFrom).
class CameraNavigation final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool move(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext& context, const QMouseEvent& event) override;
    bool wheel(const ViewContext& context, const QWheelEvent& event) override;
    bool takesKey(const ViewContext& context, const QKeyEvent& event) const override;
    bool key(const ViewContext& context, const QKeyEvent& event) override;
    void cancel() override { m_dragFrom.reset(); }

private:
    std::optional<QPointF> m_dragFrom;
    Qt::MouseButton m_button = Qt::NoButton;
};

}  // namespace voxscope::ui
