#pragma once

#include <QPoint>
#include <QWidget>
#include <optional>

#include "core/transfer/transfer_function.h"
#include "ui/merge_key.h"

namespace voxscope::ui {

class SceneDocument;

/// The assignment's editor: 256 x 256 logical pixels drawn with QPainter, the transfer
/// function's domain from entry 0 at the left to 255 at the right, value 0 at the bottom to 1 at
/// the top. The red, green, blue and alpha curves are drawn in red, green, blue and black over
/// the volume's histogram, normalised so that its largest bin reaches the full height (or on a
/// logarithmic scale). A left press or drag at (x, y) sets the chosen curves at x to y, with
/// straight lines between successive mouse positions; each stroke is one undo step.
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
    /// The widget position of entry i at value v, and back.
    static QPoint toWidget(int entry, float value);
    static int entryAt(QPoint position);
    static float valueAt(QPoint position);

    QSize sizeHint() const override { return {kSize, kSize}; }
    QSize minimumSizeHint() const override { return {kSize, kSize}; }

signals:
    /// The entry under the mouse as it moves over the editor; -1 when it leaves.
    void hovered(int entry);

protected:
    void paintEvent(QPaintEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    void drawTo(QPoint position);

    SceneDocument& m_document;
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
};

}  // namespace voxscope::ui
