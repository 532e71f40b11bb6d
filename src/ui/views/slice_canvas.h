#pragma once

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <optional>
#include <vector>

#include "core/volume/volume_slice.h"

namespace voxscope::ui {

class SceneDocument;

/// A 2D view's slice of the document's volume, over the view's scene picture while a plane is
/// chosen (issue 17): resampled on the CPU (core::sampleSlice) at the slice's natural size and
/// drawn scaled to fit, with the patient directions at the edges for a volume that has them
/// and the slice's number and position in the corner. The wheel and Page Up / Page Down step
/// a slice; a left drag sets window (across) and level (up and down), as in Slicer and OsiriX.
class SliceCanvas final : public QWidget {
    Q_OBJECT
public:
    explicit SliceCanvas(SceneDocument& document, QWidget* parent);

    /// None: hidden (the view shows its scene).
    void setAxis(std::optional<core::SliceAxis> axis);
    std::optional<core::SliceAxis> axis() const { return m_axis; }
    /// Moves by `slices` (clamped to the volume).
    void step(int slices);
    const core::SlicePlane& plane() const { return m_plane; }
    core::WindowLevel windowLevel() const { return m_window; }
    void setWindowLevel(core::WindowLevel window);
    /// The picture at the slice's natural size, as last made.
    const QImage& image() const { return m_image; }
    /// Milliseconds the last resampling took (sampleSlice and the grey mapping).
    double lastSliceMs() const { return m_lastSliceMs; }
    /// The corner's text: plane, slice number of count, position in mm.
    QString cornerText() const;
    /// Data value under a widget point, or none outside the slice.
    std::optional<double> valueAt(QPointF point) const;

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    void volumeChanged();
    /// Samples the slice again (a new plane or index), then remaps it.
    void resample(std::optional<int> index);
    /// The stored values through the window into m_image.
    void remap();
    /// Where the slice image lies in the widget: scaled to fit, its pixels' true aspect kept.
    QRectF imageRect() const;

    SceneDocument& m_document;
    std::optional<core::SliceAxis> m_axis;
    core::SlicePlane m_plane;
    std::vector<float> m_stored;
    core::WindowLevel m_window;
    QImage m_image;
    double m_lastSliceMs = 0.0;
    std::optional<QPointF> m_dragFrom;
    core::WindowLevel m_dragStart;
};

}  // namespace voxscope::ui
