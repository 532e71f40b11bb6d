#include "ui/views/interaction/slice_ruler.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>

#include "ui/views/slice_canvas.h"

namespace voxscope::ui {

bool SliceRuler::press(const ViewContext& context, const QMouseEvent& event) {
    if (event.button() != Qt::LeftButton || !(event.modifiers() & Qt::ControlModifier)) {
        return false;
    }
    m_pressAt = event.position();
    m_moved = false;
    m_dragging = true;
    m_from = context.view.sliceCanvas()->pixelAt(m_pressAt);
    context.view.setSliceRuler(std::pair(m_from, m_from));
    return true;
}

bool SliceRuler::move(const ViewContext& context, const QMouseEvent& event) {
    if (!m_dragging) {
        return false;
    }
    m_moved = m_moved ||
              (event.position() - m_pressAt).manhattanLength() >= QApplication::startDragDistance();
    context.view.setSliceRuler(
        std::pair(m_from, context.view.sliceCanvas()->pixelAt(event.position())));
    return true;
}

bool SliceRuler::release(const ViewContext& context, const QMouseEvent& event) {
    m_dragging = false;
    if (m_moved) {
        return true;
    }
    // A Ctrl + click, not a measurement: a peak at the value there, and no ruler of length 0.
    context.view.setSliceRuler(std::nullopt);
    if (const std::optional<double> value = context.view.sliceCanvas()->valueAt(event.position())) {
        context.view.addPeak(*value, QElapsedTimer(), true);
    }
    return true;
}

bool SliceRuler::takesKey(const ViewContext& context, const QKeyEvent& event) const {
    return event.key() == Qt::Key_Escape && context.view.sliceCanvas()->rulerMm().has_value();
}

bool SliceRuler::key(const ViewContext& context, const QKeyEvent& event) {
    if (!takesKey(context, event)) {
        return false;
    }
    context.view.setSliceRuler(std::nullopt);
    return true;
}

}  // namespace voxscope::ui
