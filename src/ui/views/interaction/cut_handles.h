#pragma once

#include <QPointF>
#include <array>
#include <optional>

#include "ui/document/merge_key.h"
#include "ui/views/cut_overlay.h"
#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// With the Crop tool, a left drag of a crop face's handle or of the clip plane's moves it.
/// It also keeps the view's CutOverlay showing the handles where they are now.
class CutHandles final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    void drag(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext& context, const QMouseEvent& event) override;
    void cancel() override { m_drag.reset(); }

    /// The overlay to the box and the plane as the view shows them now.
    void updateOverlay(const ViewContext& context) const;

private:
    // A drag of a crop face or of the clip plane (CutOverlay's handle numbers): the value it
    // moves (the face's fraction, the plane's distance) goes with the mouse's travel along the
    // handle's axis on the screen, `axis` pixels per unit of the value.
    struct Drag {
        int handle;
        float start;
        QPointF pressPosition;
        QPointF axis;
        MergeKey mergeKey;
    };
    /// The crop box and clip handles as the view shows them (none without the Crop tool or a
    /// loaded volume), and the screen axis of each handle (pixels per unit of its value).
    std::optional<CutOverlay::Shape> shape(const ViewContext& context,
                                           std::array<QPointF, 7>* axes = nullptr) const;

    std::optional<Drag> m_drag;
};

}  // namespace voxscope::ui
