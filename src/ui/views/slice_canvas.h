#pragma once

#include <QImage>
#include <QPointF>
#include <optional>
#include <vector>

#include "core/scene/slice_frame.h"
#include "ui/views/view_surface.h"

namespace voxscope::ui {

/// A 2D view's slice surface, over the view's scene picture while a plane is chosen: it draws a
/// core::SliceFrame, resampled on the CPU (core::sampleSlice) at the slice's natural size and
/// drawn scaled to fit, with the patient directions at the edges for a volume that has them,
/// the slice's number and position in the corner, the crosshair and the ruler. Hidden for a
/// frame without an axis. The view takes the input (the slice tools in interaction/); this
/// surface maps the view's points to the slice's pixels and values for them.
class SliceCanvas final : public ViewSurface {
    Q_OBJECT
public:
    explicit SliceCanvas(QWidget* parent);

    /// Shows this frame at once: resampled where its plane or data changed, its colours made
    /// again where the window or the function did.
    void draw(core::SliceFrame frame);
    bool framePending() const override { return false; }
    QString drawnWith() const override { return {}; }

    std::optional<core::SliceAxis> axis() const { return m_frame.axis; }
    /// The plane shown: valid while samples are (hasSlice).
    const core::SlicePlane& plane() const { return m_frame.plane; }
    bool hasSlice() const { return !m_stored.empty(); }
    core::WindowLevel windowLevel() const { return m_frame.window; }
    /// The picture at the slice's natural size, as last made.
    const QImage& image() const { return m_image; }
    /// Milliseconds the last resampling took (sampleSlice and the grey mapping).
    double lastSliceMs() const { return m_lastSliceMs; }
    /// The corner's text: plane, slice number of count, position in mm.
    QString cornerText() const;
    /// The point lies on the slice's picture.
    bool shows(QPointF point) const;
    /// Data value under a widget point, or none outside the slice.
    std::optional<double> valueAt(QPointF point) const;
    /// The status bar's line for a widget point: the value of the voxel nearest to it (data
    /// units), its index and its patient position in mm; empty outside the volume.
    QString probeText(QPointF point) const;
    /// A widget point as a slice pixel position (centres at whole numbers), and back.
    glm::dvec2 pixelAt(QPointF point) const;
    QPointF widgetAt(glm::dvec2 pixel) const;
    /// The ruler's length in mm, while one is drawn.
    std::optional<double> rulerMm() const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    /// Resamples the plane where it or the data changed; true where it did.
    bool resample(const core::SliceFrame& frame);
    /// The stored values through the window (or the transfer function) into m_image.
    void remap();
    /// Where the slice image lies in the widget: scaled to fit, its pixels' true aspect kept.
    QRectF imageRect() const;
    void paintCrosshair(QPainter& painter) const;
    void paintRuler(QPainter& painter) const;
    void paintEdgeLetters(QPainter& painter) const;

    core::SliceFrame m_frame;
    std::vector<float> m_stored;  // m_frame's plane of its volume, as stored
    QImage m_image;
    double m_lastSliceMs = 0.0;
};

}  // namespace voxscope::ui
