#include "ui/transfer/gradient_opacity_editor.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/document/scene_document.h"

namespace voxscope::ui {

namespace {

constexpr int kLastEntry = GradientOpacityEditor::kWidth - 1;
constexpr int kPlotBottom = GradientOpacityEditor::kHeight - 1;  // factor 0
constexpr int kPlotTop = 2;  // factor 1, below the edge so that a curve at 1 shows
constexpr float kPlotSpan = float(kPlotBottom - kPlotTop);
// Enough voxels for a backdrop: counting every 8th of a 512^3 volume takes a few ms.
constexpr std::size_t kMaxHistogramVoxels = std::size_t(1) << 22;

}  // namespace

GradientOpacityEditor::GradientOpacityEditor(SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    setObjectName("gradientOpacityEditor");
    setFixedSize(sizeHint());
    setCursor(Qt::CrossCursor);
    setToolTip(
        tr("Gradient opacity: each sample's opacity times this factor of its gradient "
           "magnitude. Draw with the left button."));
    connect(&m_document, &SceneDocument::renderSettingsChanged, this,
            qOverload<>(&GradientOpacityEditor::update));
    connect(&m_document, &SceneDocument::volumeChanged, this,
            qOverload<>(&GradientOpacityEditor::update));
}

int GradientOpacityEditor::entryAt(int x) { return std::clamp(x, 0, kLastEntry); }

float GradientOpacityEditor::factorAt(int y) {
    return std::clamp(1.0f - float(y - kPlotTop) / kPlotSpan, 0.0f, 1.0f);
}

void GradientOpacityEditor::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        return;
    }
    m_drawing = true;
    m_stroke = MergeKey::renderSettingDrag();  // a fresh key: one undo step per stroke
    m_lastEntry = entryAt(event->position().toPoint().x());
    m_lastFactor = factorAt(event->position().toPoint().y());
    drawTo(event->position().toPoint());
}

void GradientOpacityEditor::mouseMoveEvent(QMouseEvent* event) {
    if (m_drawing) {
        drawTo(event->position().toPoint());
    }
}

void GradientOpacityEditor::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_drawing = false;
    }
}

// From the last position to this one, so that a fast stroke leaves no gaps.
void GradientOpacityEditor::drawTo(QPoint position) {
    const int entry = entryAt(position.x());
    const float factor = factorAt(position.y());
    core::GradientOpacity function = m_document.renderSettings().gradientOpacity;
    function.drawLine(m_lastEntry, m_lastFactor, entry, factor);
    function.setEnabled(true);  // drawing on the curve means using it
    m_document.setGradientOpacity(function, tr("Draw the gradient opacity"), m_stroke);
    m_lastEntry = entry;
    m_lastFactor = factor;
}

const std::vector<double>& GradientOpacityEditor::histogram() const {
    const LoadedVolume& loaded = m_document.loadedVolume();
    const float span = m_document.renderSettings().gradientOpacity.maxMagnitude();
    if (m_histogramVolume == m_document.volumeVersion() && m_histogramSpan == span) {
        return m_histogram;
    }
    m_histogramVolume = m_document.volumeVersion();
    m_histogramSpan = span;
    m_histogram.clear();
    if (loaded.volume && loaded.gradients) {
        const std::size_t voxels = loaded.gradients->texels().size();
        const std::size_t stride = std::max<std::size_t>(1, voxels / kMaxHistogramVoxels);
        m_histogram = core::gradientMagnitudeHistogram(*loaded.gradients, *loaded.volume, span,
                                                       kWidth, stride);
    }
    return m_histogram;
}

void GradientOpacityEditor::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(QRect(0, 0, kWidth, kHeight), QColor(30, 30, 30));
    paintHistogram(painter);
    paintCurve(painter);
    paintLabels(painter);
}

// Faint bars, log scaled: the few voxels on boundaries would not show on a linear scale beside
// the many inside homogeneous regions.
void GradientOpacityEditor::paintHistogram(QPainter& painter) const {
    const std::vector<double>& counts = histogram();
    if (counts.empty()) {
        return;
    }
    const double largest = *std::max_element(counts.begin(), counts.end());
    if (!(largest > 0.0)) {
        return;
    }
    const double top = std::log1p(largest);
    painter.setPen(QColor(90, 90, 90));
    for (int x = 0; x < kWidth; ++x) {
        const double height = std::log1p(counts[std::size_t(x)]) / top * kPlotBottom;
        if (height >= 1.0) {
            painter.drawLine(x, kPlotBottom, x, kPlotBottom - int(height));
        }
    }
}

void GradientOpacityEditor::paintCurve(QPainter& painter) const {
    const core::GradientOpacity& function = m_document.renderSettings().gradientOpacity;
    QPainterPath path;
    for (int i = 0; i < kWidth; ++i) {
        const QPointF point(i, kPlotTop + (1.0 - function.factors()[std::size_t(i)]) * kPlotSpan);
        i == 0 ? path.moveTo(point) : path.lineTo(point);
    }
    painter.setRenderHint(QPainter::Antialiasing);
    // Grey when off: the renderers ignore it then.
    painter.setPen(QPen(function.enabled() ? QColor(240, 200, 60) : QColor(120, 120, 120), 1.5));
    painter.drawPath(path);
    painter.setRenderHint(QPainter::Antialiasing, false);
}

void GradientOpacityEditor::paintLabels(QPainter& painter) const {
    const float span = m_document.renderSettings().gradientOpacity.maxMagnitude();
    const QRect labels(0, kHeight, kWidth, kLabelHeight);
    painter.fillRect(labels, palette().window());
    painter.setPen(palette().color(QPalette::WindowText));
    QFont font = painter.font();
    font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.85));
    painter.setFont(font);
    painter.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, "0");
    painter.drawText(labels, Qt::AlignHCenter | Qt::AlignVCenter, tr("|gradient|, units/mm"));
    painter.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, QString::number(span, 'g', 4));
}

}  // namespace voxscope::ui
