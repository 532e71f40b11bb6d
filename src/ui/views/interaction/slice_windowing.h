#pragma once

#include "core/volume/volume_slice.h"
#include "ui/document/merge_key.h"
#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// Over a slice: a left drag sets window (across) and level (up and down), as in Slicer and
/// OsiriX, one undo step per drag; a click (press and release in place) moves the crosshair
/// there. Keys 1-4 give the CT presets, 0 the full range.
class SliceWindowing final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool move(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext& context, const QMouseEvent& event) override;
    bool takesKey(const ViewContext& context, const QKeyEvent& event) const override;
    bool key(const ViewContext& context, const QKeyEvent& event) override;

private:
    QPointF m_pressAt;
    bool m_moved = false;     // the press went further than a click
    bool m_dragging = false;  // between its press and release: hovering changes nothing
    core::WindowLevel m_start;
    MergeKey m_mergeKey;
};

}  // namespace voxscope::ui
