#include "ui/views/interaction/slice_crosshair_drag.h"

#include <QMouseEvent>

#include "ui/views/interaction/slice_commands.h"

namespace voxscope::ui {

bool SliceCrosshairDrag::press(const ViewContext& context, const QMouseEvent& event) {
    if (event.button() != Qt::LeftButton || !(event.modifiers() & Qt::ShiftModifier)) {
        return false;
    }
    m_dragging = true;
    return move(context, event);
}

bool SliceCrosshairDrag::move(const ViewContext& context, const QMouseEvent& event) {
    if (!m_dragging) {
        return false;
    }
    slice_commands::moveCrosshairTo(context.document, *context.view.sliceCanvas(),
                                    event.position());
    return true;
}

bool SliceCrosshairDrag::release(const ViewContext&, const QMouseEvent&) {
    m_dragging = false;
    return true;
}

}  // namespace voxscope::ui
