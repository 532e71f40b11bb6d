#include "ui/views/interaction/slice_windowing.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <algorithm>

#include "ui/document/scene_document.h"
#include "ui/views/interaction/slice_commands.h"
#include "ui/views/interaction/slice_keys.h"
#include "ui/views/slice_canvas.h"

namespace voxscope::ui {

bool SliceWindowing::press(const ViewContext& context, const QMouseEvent& event) {
    if (event.button() != Qt::LeftButton) {
        return false;
    }
    m_pressAt = event.position();
    m_moved = false;
    m_dragging = true;
    m_start = context.view.sliceCanvas()->windowLevel();
    m_mergeKey = MergeKey::sliceWindowDrag();
    return true;
}

bool SliceWindowing::move(const ViewContext& context, const QMouseEvent& event) {
    if (!m_dragging) {
        return false;
    }
    const QPointF travel = event.position() - m_pressAt;
    m_moved = m_moved || travel.manhattanLength() >= QApplication::startDragDistance();
    if (!m_moved) {
        return true;
    }
    // A full drag across the view spans the volume's whole range, as in Slicer.
    const auto& volume = context.document.loadedVolume().volume;
    const double range = volume ? core::defaultWindowLevel(*volume).width : 1.0;
    const QSizeF size = context.view.viewSize();
    slice_commands::setWindowLevel(
        context.document,
        {m_start.width + travel.x() / std::max(size.width(), 1.0) * range,
         m_start.level - travel.y() / std::max(size.height(), 1.0) * range},
        m_mergeKey);
    return true;
}

bool SliceWindowing::release(const ViewContext& context, const QMouseEvent& event) {
    m_dragging = false;
    if (!m_moved) {
        // A click, not a drag.
        slice_commands::moveCrosshairTo(context.document, *context.view.sliceCanvas(),
                                        event.position());
    }
    return true;
}

bool SliceWindowing::takesKey(const ViewContext&, const QKeyEvent& event) const {
    if (event.modifiers() != Qt::NoModifier) {
        return false;
    }
    return event.key() == kFullRangeKey ||
           std::find(kPresetKeys.begin(), kPresetKeys.end(), event.key()) != kPresetKeys.end();
}

bool SliceWindowing::key(const ViewContext& context, const QKeyEvent& event) {
    if (!takesKey(context, event)) {
        return false;
    }
    if (event.key() == kFullRangeKey) {
        slice_commands::applyFullRange(context.document);
    } else {
        const auto preset = std::find(kPresetKeys.begin(), kPresetKeys.end(), event.key());
        slice_commands::applyPreset(context.document, std::size_t(preset - kPresetKeys.begin()));
    }
    return true;
}

}  // namespace voxscope::ui
