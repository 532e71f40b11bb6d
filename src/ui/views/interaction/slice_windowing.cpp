#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <algorithm>

#include "core/volume/volume_slice.h"
#include "ui/document/merge_key.h"
#include "ui/document/scene_document.h"
#include "ui/views/interaction/interactions.h"
#include "ui/views/interaction/slice_commands.h"
#include "ui/views/interaction/slice_keys.h"
#include "ui/views/slice_canvas.h"

namespace voxscope::ui {

namespace {

class SliceWindowing final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override {
        if (event.button() != Qt::LeftButton) {
            return false;
        }
        m_pressAt = event.position();
        m_moved = false;
        m_start = context.view.sliceCanvas()->windowLevel();
        m_mergeKey = MergeKey::sliceWindowDrag();
        return true;
    }

    void drag(const ViewContext& context, const QMouseEvent& event) override {
        const QPointF travel = event.position() - m_pressAt;
        m_moved = m_moved || travel.manhattanLength() >= QApplication::startDragDistance();
        if (!m_moved) {
            return;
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
    }

    bool release(const ViewContext& context, const QMouseEvent& event) override {
        if (!m_moved) {
            // A click, not a drag.
            slice_commands::moveCrosshairTo(context.document, *context.view.sliceCanvas(),
                                            event.position());
        }
        return true;
    }

    bool takesKey(const ViewContext&, const QKeyEvent& event) const override {
        if (event.modifiers() != Qt::NoModifier) {
            return false;
        }
        return event.key() == kFullRangeKey ||
               std::find(kPresetKeys.begin(), kPresetKeys.end(), event.key()) != kPresetKeys.end();
    }

    bool key(const ViewContext& context, const QKeyEvent& event) override {
        if (!takesKey(context, event)) {
            return false;
        }
        if (event.key() == kFullRangeKey) {
            slice_commands::applyFullRange(context.document);
        } else {
            const auto preset = std::find(kPresetKeys.begin(), kPresetKeys.end(), event.key());
            slice_commands::applyPreset(context.document,
                                        std::size_t(preset - kPresetKeys.begin()));
        }
        return true;
    }

private:
    QPointF m_pressAt;
    bool m_moved = false;  // the press went further than a click
    core::WindowLevel m_start;
    MergeKey m_mergeKey;
};

}  // namespace

std::unique_ptr<ViewInteraction> makeSliceWindowing() { return std::make_unique<SliceWindowing>(); }

}  // namespace voxscope::ui
