#pragma once

#include <QPointF>
#include <QWidget>
#include <array>
#include <optional>

namespace voxscope::ui {

/// Drawn over a view while the Crop tool is chosen, letting the mouse through (the view takes
/// the drags): the crop box's twelve edges, a handle on each face a drag can move, and, with
/// the clip plane on, a diamond where the plane meets the line through the box's centre along
/// its normal, with a stroke along the normal. All in the view's logical pixels.
class CutOverlay final : public QWidget {
    Q_OBJECT
public:
    /// Index of the clip plane's handle, after the crop's faces 0..5 (core::kCropFaces).
    static constexpr int kClipHandle = 6;

    struct Shape {
        std::array<QPointF, 8> corners;  // corner i: x high if bit 0, y if bit 1, z if bit 2
        /// Face handles (core's numbering, 2 axis + end); none where a face's axis points at
        /// the viewer, which a drag could not move.
        std::array<std::optional<QPointF>, 6> faces;
        std::optional<QPointF> clipAnchor;
        QPointF clipNormalEnd;
        int active = -1;  // the handle being dragged, or -1
    };

    explicit CutOverlay(QWidget* parent);
    /// None: nothing drawn (another tool, or no volume).
    void setShape(const std::optional<Shape>& shape);
    const std::optional<Shape>& shape() const { return m_shape; }
    /// The handle within kGrabPixels of a point, the nearest, or -1.
    int handleAt(QPointF point) const;
    static constexpr double kGrabPixels = 10.0;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::optional<Shape> m_shape;
};

}  // namespace voxscope::ui
