#include <QKeyEvent>
#include <QMouseEvent>
#include <QPointF>
#include <QWheelEvent>
#include <cmath>
#include <optional>

#include "ui/views/interaction/interactions.h"
#include "ui/views/interaction/look_from.h"

namespace voxscope::ui {

namespace {

// Degrees the perspective camera turns per pixel of a right drag.
constexpr float kOrbitDegreesPerPixel = 0.4f;
// Zoom factor per wheel notch (120 units of angleDelta).
constexpr float kZoomPerNotch = 1.15f;

const LookFrom* lookFromKey(const ViewContext& context, const QKeyEvent& event) {
    if (context.view.camera().kind != core::ViewKind::Perspective) {
        return nullptr;
    }
    const Qt::KeyboardModifiers modifiers = event.modifiers();
    if (modifiers != Qt::NoModifier && modifiers != Qt::ControlModifier) {
        return nullptr;
    }
    for (const LookFrom& direction : kLookFrom) {
        if (direction.digit == event.key() &&
            direction.withCtrl == (modifiers == Qt::ControlModifier)) {
            return &direction;
        }
    }
    return nullptr;
}

class CameraNavigation final : public ViewInteraction {
public:
    bool press(const ViewContext&, const QMouseEvent& event) override {
        if (event.button() != Qt::RightButton && event.button() != Qt::MiddleButton) {
            return false;
        }
        m_dragFrom = event.position();
        m_button = event.button();
        return true;
    }

    void drag(const ViewContext& context, const QMouseEvent& event) override {
        const QPointF delta = event.position() - m_dragFrom;
        m_dragFrom = event.position();
        core::ViewCamera& camera = context.view.camera();
        const bool pan = m_button == Qt::MiddleButton || (event.modifiers() & Qt::ShiftModifier) ||
                         camera.kind != core::ViewKind::Perspective;
        if (pan) {
            camera.panByPixels({float(delta.x()), float(delta.y())},
                               float(context.view.viewSize().height()));
        } else {
            camera.orbitBy(-kOrbitDegreesPerPixel * float(delta.x()),
                           kOrbitDegreesPerPixel * float(delta.y()));
        }
        context.view.cameraMoved();
    }

    bool release(const ViewContext&, const QMouseEvent&) override { return true; }

    bool wheel(const ViewContext& context, const QWheelEvent& event) override {
        const float notches = float(event.angleDelta().y()) / 120.0f;
        context.view.noteInteraction();
        context.view.camera().zoomBy(std::pow(kZoomPerNotch, notches));
        context.view.cameraMoved();
        return true;
    }

    bool takesKey(const ViewContext& context, const QKeyEvent& event) const override {
        return lookFromKey(context, event) != nullptr;
    }

    bool key(const ViewContext& context, const QKeyEvent& event) override {
        const LookFrom* direction = lookFromKey(context, event);
        if (!direction) {
            return false;
        }
        core::ViewCamera& camera = context.view.camera();
        camera.orbit.azimuthDeg = direction->azimuthDeg;
        camera.orbit.elevationDeg = direction->elevationDeg;
        context.view.cameraMoved();
        return true;
    }

private:
    QPointF m_dragFrom;  // where the last press or move of the drag was
    Qt::MouseButton m_button = Qt::NoButton;
};

}  // namespace

std::unique_ptr<ViewInteraction> makeCameraNavigation() {
    return std::make_unique<CameraNavigation>();
}

}  // namespace voxscope::ui
