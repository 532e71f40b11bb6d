#pragma once

#include <QPointF>
#include <cstddef>
#include <functional>
#include <optional>

#include "core/transfer/transfer_peaks.h"
#include "ui/document/merge_key.h"

class QPainter;

namespace voxscope::ui {

class SceneDocument;

/// How the editor lays the entries out (its zoom and height), as it tells the handles: widget x
/// of a continuous entry position and back, and the widget row of value 0 (value 1 is row 0).
struct EditorAxes {
    std::function<double(double)> xOfEntry;
    std::function<double(double)> entryPositionAt;
    double bottomRow;
};

/// The transfer-function editor's handles for the document's peaks: each peak is a
/// dot in its colour at its centre (x) and opacity (y), with a line one width either side. A
/// left drag of a dot moves the peak (x: centre, y: opacity); with Shift held at the press, or
/// the wheel over the dot, it changes the width. Each drag is one undo step. Positions are the
/// editor's widget pixels; the editor owns this and hands it the events on a handle.
class TransferPeakHandles {
public:
    TransferPeakHandles(SceneDocument& document, EditorAxes axes);

    /// Widget position of peak `index`'s dot.
    QPointF position(std::size_t index) const;
    /// The peak whose dot lies within kHitRadius of `point` (the last drawn, on top, first).
    std::optional<std::size_t> hit(QPointF point) const;
    void paint(QPainter& painter) const;

    /// A press on a dot starts its drag (true); elsewhere nothing (false).
    bool press(QPointF point, bool changeWidth);
    void drag(QPointF point);
    void release() { m_drag.reset(); }
    bool dragging() const { return m_drag.has_value(); }
    /// The wheel over a dot: each notch up widens the peak by kWheelWidthFactor, down narrows
    /// it; false where no dot is under `point`. Successive notches over one peak, with no other
    /// edit between them, are one undo step.
    bool wheel(QPointF point, double notches);
    /// Right-click or Delete over a dot removes its peak; false where none is there.
    bool removeAt(QPointF point);

    static constexpr double kDotRadius = 4.5;
    static constexpr double kHitRadius = 7.0;
    static constexpr double kWheelWidthFactor = 1.25;

private:
    /// Data value at widget x, and back, over the document's range and the editor's view.
    double valueAtX(double x) const;
    double xOfValue(double value) const;

    struct Drag {
        std::size_t index;
        core::TransferPeak start;
        QPointF grabOffset;  // the dot's position minus the press point: the dot does not jump
        QPointF pressAt;
        bool changeWidth;
        MergeKey mergeKey;
    };
    SceneDocument& m_document;
    EditorAxes m_axes;
    std::optional<Drag> m_drag;
    std::optional<std::size_t> m_wheelPeak;  // the peak the last wheel burst widened
    MergeKey m_wheelKey;
};

}  // namespace voxscope::ui
