#pragma once

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <cstddef>
#include <glm/vec2.hpp>
#include <optional>
#include <vector>

#include "core/volume/volume_slice.h"
#include "ui/document/merge_key.h"

namespace voxscope::ui {

class SceneDocument;

/// A 2D view's slice of the document's volume, over the view's scene picture while a plane is
/// chosen (issue 17): resampled on the CPU (core::sampleSlice) at the slice's natural size and
/// drawn scaled to fit, with the patient directions at the edges for a volume that has them
/// and the slice's number and position in the corner. It shows what the document's slice
/// state says for its view (SceneDocument::slices), and changes it:
/// - the wheel and Page Up / Page Down step a slice;
/// - a left drag sets window (across) and level (up and down), as in Slicer and OsiriX, one
///   undo step per drag; keys 1-4 and the context menu give the CT presets;
/// - a click (press and release in place) or a Shift + left drag moves the crosshair there,
///   and the other slice views step to the slices through it;
/// - a Ctrl + left drag measures a line in mm (Escape clears it); a Ctrl + click (press and
///   release in place) asks for a transfer-function peak at the value under it (issue 19).
class SliceCanvas final : public QWidget {
    Q_OBJECT
public:
    /// `view`: which 2D view's slice (0 top, 1 front, 2 side).
    SliceCanvas(SceneDocument& document, std::size_t view, QWidget* parent);

    std::optional<core::SliceAxis> axis() const { return m_axis; }
    /// Moves by `slices` (clamped to the volume).
    void step(int slices);
    const core::SlicePlane& plane() const { return m_plane; }
    core::WindowLevel windowLevel() const;
    void setWindowLevel(core::WindowLevel window, MergeKey mergeKey = {});
    /// The picture at the slice's natural size, as last made.
    const QImage& image() const { return m_image; }
    /// Milliseconds the last resampling took (sampleSlice and the grey mapping).
    double lastSliceMs() const { return m_lastSliceMs; }
    /// The corner's text: plane, slice number of count, position in mm.
    QString cornerText() const;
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

    /// CT windows in Hounsfield units (the four).
    struct Preset {
        const char* name;
        core::WindowLevel window;
    };
    static const std::vector<Preset>& ctPresets();
    void applyPreset(std::size_t index);
    void applyFullRange();
    /// Back to the window of the volume's histogram (SceneDocument::sliceWindow).
    void applyAutomatic();
    void setThroughTransferFunction(bool through);

signals:
    /// The status bar's line for the point under the cursor (probeText); empty on leaving.
    void probed(const QString& text);
    /// Ctrl+click on the slice: the value under the cursor (valueAt), in data units.
    void peakRequested(double dataValue);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    enum class Drag { None, Window, Crosshair, Ruler };
    /// Shows what the document's state says for this view: hidden for the scene, the plane
    /// resampled where it changed.
    void sync();
    /// The stored values through the window (or the transfer function) into m_image.
    void remap();
    /// Where the slice image lies in the widget: scaled to fit, its pixels' true aspect kept.
    QRectF imageRect() const;
    void moveCrosshairTo(QPointF point);
    void paintCrosshair(QPainter& painter) const;
    void paintRuler(QPainter& painter) const;

    SceneDocument& m_document;
    std::size_t m_view;
    std::optional<core::SliceAxis> m_axis;
    core::SlicePlane m_plane;
    quint64 m_sampledVersion = 0;  // the document's volumeVersion the samples are of
    std::vector<float> m_stored;
    QImage m_image;
    double m_lastSliceMs = 0.0;
    Drag m_drag = Drag::None;
    QPointF m_pressAt;
    bool m_moved = false;  // the press went further than a click
    core::WindowLevel m_dragStart;
    MergeKey m_dragKey;
    std::optional<std::pair<glm::dvec2, glm::dvec2>> m_ruler;  // slice pixel positions
};

}  // namespace voxscope::ui
