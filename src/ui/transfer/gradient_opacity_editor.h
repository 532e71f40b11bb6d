#pragma once

#include <QWidget>
#include <cstdint>
#include <vector>

#include "core/transfer/gradient_opacity.h"
#include "ui/document/merge_key.h"

namespace voxscope::ui {

class SceneDocument;

/// The fifth, optional curve: the gradient-opacity factor (0 at the bottom, 1 at the top) over
/// the gradient magnitude, 0 at the left to the function's largest magnitude at the right (data
/// units per mm, labelled under the curve), over a faint logarithmic histogram of the volume's
/// gradient magnitudes. Freehand drawing as in the transfer-function editor: the left button
/// draws straight lines between successive mouse positions, and each stroke is one undo step of
/// the document (SceneDocument::setGradientOpacity).
class GradientOpacityEditor : public QWidget {
    Q_OBJECT

public:
    static constexpr int kWidth = core::GradientOpacity::kEntryCount;  // one pixel per entry
    static constexpr int kHeight = 64;
    static constexpr int kLabelHeight = 16;  // the axis labels under the plot

    explicit GradientOpacityEditor(SceneDocument& document, QWidget* parent = nullptr);

    QSize sizeHint() const override { return {kWidth, kHeight + kLabelHeight}; }
    QSize minimumSizeHint() const override { return sizeHint(); }

    /// The plot's entry and factor under a widget position (clamped to the plot).
    static int entryAt(int x);
    static float factorAt(int y);
    /// The histogram bins as drawn: kWidth counts over [0, maxMagnitude] of the function (empty
    /// without a volume or its precomputed gradients). Counted again only when the volume or
    /// the span changed.
    const std::vector<double>& histogram() const;

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    void drawTo(QPoint position);

    void paintHistogram(class QPainter& painter) const;
    void paintCurve(QPainter& painter) const;
    void paintLabels(QPainter& painter) const;

    SceneDocument& m_document;
    bool m_drawing = false;
    int m_lastEntry = 0;
    float m_lastFactor = 0.0f;
    MergeKey m_stroke;
    // A cache, and what it was made for.
    mutable std::vector<double> m_histogram;
    mutable quint64 m_histogramVolume = 0;
    mutable float m_histogramSpan = 0.0f;
};

}  // namespace voxscope::ui
