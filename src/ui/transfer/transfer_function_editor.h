#pragma once

#include <QPoint>
#include <QWidget>
#include <optional>

#include "core/transfer/transfer_function.h"
#include "core/volume/histogram.h"
#include "ui/document/merge_key.h"
#include "ui/transfer/transfer_peak_handles.h"

namespace voxscope::ui {

class SceneDocument;

/// The assignment's editor: 256 x 256 logical pixels drawn with QPainter, the transfer
/// function's domain from entry 0 at the left to 255 at the right, value 0 at the bottom to 1 at
/// the top. The red, green, blue and alpha curves are drawn in red, green, blue and black over
/// the volume's histogram, normalised so that its largest bin reaches the full height (or on a
/// logarithmic scale). A left press or drag at (x, y) sets the chosen curves at x to y, with
/// straight lines between successive mouse positions; each stroke is one undo step. Strokes
/// edit the base under the document's peaks; the curves drawn are the function the views get
/// (the peaks laid over the base), and each peak has a handle (TransferPeakHandles) that a left
/// drag moves (Shift+drag or the wheel over it: its width) and a right-click or Delete over it
/// removes.
///
/// The view can zoom into a sub-range of the entries (the wheel, centred on the cursor) and pan
/// (Shift+wheel, or a middle drag); a middle double-click or resetZoom() shows all 256 again.
/// Zoom is a view only: the function and its range stay (the panel's "Set range to view" is the
/// edit that narrows the range), a stroke while zoomed edits only the entries in view, and the
/// histogram is counted again over the values in view, one bar a pixel.
class TransferFunctionEditor : public QWidget {
    Q_OBJECT

public:
    static constexpr int kSize = 256;

    explicit TransferFunctionEditor(SceneDocument& document, QWidget* parent = nullptr);

    void setChannels(core::Channels channels) { m_channels = channels; }
    core::Channels channels() const { return m_channels; }
    void setLogarithmic(bool logarithmic);
    bool logarithmic() const { return m_logarithmic; }

    /// The height in pixels of histogram bin i's bar (0 to kSize): over the largest count
    /// with a log scale, else over a robust maximum (histogramScale).
    int barHeight(int bin) const;
    /// Bin i's bar is cut at the top (linear scale: one of the largest 2%), and marked so.
    bool barIsCut(int bin) const;
    /// Of the channels whose curves share the segment from `entry` to entry + 1, the one that
    /// draws it (they take turns every kStripeEntries entries).
    static int segmentOwner(const core::TransferFunction& function, int entry, int channel);
    static constexpr int kStripeEntries = 6;
    /// The widget position of entry i at value v unzoomed, and back (y: value, either way).
    static QPoint toWidget(int entry, float value);
    static float valueAt(QPoint position);
    /// The entry a stroke at this position edits: the nearest one in view.
    int entryAt(QPoint position) const;

    /// The entries in view, as continuous entry positions: [0, 255] unzoomed.
    double viewStart() const { return m_viewStart; }
    double viewEnd() const { return m_viewEnd; }
    bool isZoomed() const { return m_viewStart > 0.0 || m_viewEnd < kLastEntry; }
    /// The continuous entry position at widget x, and back.
    double entryPositionAt(double x) const;
    double xOfEntry(double entryPosition) const;
    /// Zooms by `factor` (> 1: in) keeping the entry at widget x under it; at most
    /// kMinViewEntries in view, never beyond the 256 entries.
    void zoomAt(double x, double factor);
    /// Moves the view by this many widget pixels (> 0: towards higher values).
    void pan(double pixels);
    void resetZoom();
    static constexpr double kMinViewEntries = 8.0;
    static constexpr double kWheelZoom = 1.25;  // per notch

    /// The histogram drawn: the document's (unzoomed) or counted over the view's values.
    const core::Histogram& shownHistogram() const;
    const TransferPeakHandles& peakHandles() const { return m_peaks; }

    QSize sizeHint() const override { return {kSize, kSize}; }
    QSize minimumSizeHint() const override { return {kSize, kSize}; }

signals:
    /// The entry under the mouse as it moves over the editor; -1 when it leaves.
    void hovered(int entry);
    /// The entries in view changed (zoom, pan, reset).
    void viewChanged();

protected:
    void paintEvent(QPaintEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    bool event(QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    void drawTo(QPoint position);
    void setView(double start, double end);
    static constexpr double kLastEntry = core::kTransferEntryCount - 1;

    SceneDocument& m_document;
    TransferPeakHandles m_peaks{
        m_document,
        {[this](double entry) { return xOfEntry(entry); },
         [this](double x) { return entryPositionAt(x); }, double(kSize - 1)}};
    std::optional<QPointF> m_hoverAt;  // the mouse over the editor: where Delete removes a peak
    core::Channels m_channels = core::Channels::all();
    /// The count a full-height bar stands for.
    double histogramScale() const;
    int barHeight(int bin, double scale) const;
    bool barIsCut(int bin, double scale) const;
    static constexpr int kClippedShare = 2;   // percent of the bins cut on the linear scale
    static constexpr int kCutMarkHeight = 4;  // pixels of red at the top of a cut bar
    bool m_logarithmic = true;  // CT histograms are dominated by air: see the tissue first
    std::optional<QPoint> m_lastPosition;  // during a stroke
    MergeKey m_strokeKey;                  // a new one at each press
    double m_viewStart = 0.0;
    double m_viewEnd = kLastEntry;
    std::optional<double> m_panFrom;  // widget x of a middle drag
    // The zoomed view's histogram, counted for the domain it was counted over.
    mutable core::Histogram m_viewHistogram;
    mutable quint64 m_viewHistogramVolume = 0;
};

}  // namespace voxscope::ui
