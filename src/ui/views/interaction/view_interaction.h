#pragma once

#include <QPointF>
#include <QSizeF>
#include <QString>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <utility>

#include "core/scene/picking.h"
#include "core/scene/view_camera.h"

class QElapsedTimer;
class QKeyEvent;
class QMouseEvent;
class QWheelEvent;

namespace voxscope::ui {

class CutOverlay;
class SceneDocument;
class SliceCanvas;

/// What a left drag does: on a node, nothing (Select), move it (Translate) or turn it
/// (Rotate); with Crop, the crop box's faces and the clip plane show handles to drag.
enum class Tool { Select, Translate, Rotate, Crop };

/// What a view does for its interaction objects (ViewportWidget implements it): its camera,
/// its rays and projections, its overlays, and what it tells the rest of the window.
class ViewHost {
public:
    virtual core::ViewCamera& camera() = 0;
    /// Logical pixels.
    virtual QSizeF viewSize() const = 0;
    /// The world ray under a point of the view (logical pixels from its top-left corner).
    virtual core::Ray rayAt(QPointF point) const = 0;
    /// Where a world point appears in the view, in logical pixels.
    virtual QPointF project(glm::vec3 world) const = 0;
    /// The camera changed: the view redraws and says so.
    virtual void cameraMoved() = 0;
    /// A step of an interaction: frames drop to reduced resolution where full ones are slow.
    virtual void noteInteraction() = 0;
    virtual CutOverlay& cutOverlay() = 0;
    /// The slice the view shows, or null (the perspective view has none).
    virtual SliceCanvas* sliceCanvas() const = 0;
    /// The slice's ruler (slice pixel positions), drawn with the slice; none: no ruler.
    virtual void setSliceRuler(std::optional<std::pair<glm::dvec2, glm::dvec2>> ruler) = 0;
    /// The status bar's line for the point under the cursor over a slice; empty on leaving.
    virtual void probe(const QString& text) = 0;
    /// A Ctrl+click's transfer-function peak at this value (data units): on the volume in the
    /// 3D picture (the next frame timed from `clock`), or on a slice (`fromSlice`).
    virtual void addPeak(double dataValue, const QElapsedTimer& clock, bool fromSlice) = 0;

protected:
    ~ViewHost() = default;
};

/// What an interaction object sees for one event: the document, the view and the tool chosen.
struct ViewContext {
    SceneDocument& document;
    ViewHost& view;
    Tool tool;
};

/// One way of using the mouse and the keys in a view (Inviwo's InteractionHandler). The view
/// offers each event to its objects in order, and each says whether it took it; the first that
/// takes a press owns the gesture, and the moves (drag) and the release of that button go to it
/// alone. A move without a gesture (hovering) is no object's: the view's probe follows it.
class ViewInteraction {
public:
    virtual ~ViewInteraction() = default;
    virtual bool press(const ViewContext&, const QMouseEvent&) { return false; }
    virtual void drag(const ViewContext&, const QMouseEvent&) {}
    virtual bool release(const ViewContext&, const QMouseEvent&) { return false; }
    virtual bool wheel(const ViewContext&, const QWheelEvent&) { return false; }
    /// Whether key() would take this key now. Asked before the window's shortcuts and the
    /// widget with the keyboard focus see it: a key a view takes reaches neither.
    virtual bool takesKey(const ViewContext&, const QKeyEvent&) const { return false; }
    virtual bool key(const ViewContext&, const QKeyEvent&) { return false; }
    /// The gesture in progress ends without its release (the tool changed, the view hid).
    virtual void cancel() {}
};

}  // namespace voxscope::ui
