#include "ui/transfer_function_editor.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/scene_document.h"

namespace voxscope::ui {

namespace {

constexpr int kLast = TransferFunctionEditor::kSize - 1;

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    setFixedSize(kSize, kSize);
    setCursor(Qt::CrossCursor);
    setMouseTracking(true);  // the panel's readout follows the mouse
    connect(&m_document, &SceneDocument::transferFunctionChanged, this,
            qOverload<>(&TransferFunctionEditor::update));
    connect(&m_document, &SceneDocument::volumeChanged, this,
            qOverload<>(&TransferFunctionEditor::update));
}

void TransferFunctionEditor::setLogarithmic(bool logarithmic) {
    m_logarithmic = logarithmic;
    update();
}

double TransferFunctionEditor::histogramScale() const {
    const auto& counts = m_document.loadedVolume().histogram.counts;
    if (counts.empty()) {
        return 0.0;
    }
    std::vector<std::uint64_t> sorted(counts.begin(), counts.end());
    std::sort(sorted.begin(), sorted.end());
    if (m_logarithmic) {
        return double(sorted.back());
    }
    // Linear: one background bin (air, the lobster's 0) would flatten every other bar, so the
    // scale is the largest count once the largest 2% of the bins are set aside; those are
    // drawn to the top and marked as cut.
    const std::size_t robust = sorted.size() - 1 - sorted.size() * kClippedShare / 100;
    return double(std::max<std::uint64_t>(sorted[robust], 1));
}

int TransferFunctionEditor::barHeight(int bin) const { return barHeight(bin, histogramScale()); }

bool TransferFunctionEditor::barIsCut(int bin) const { return barIsCut(bin, histogramScale()); }

int TransferFunctionEditor::barHeight(int bin, double scale) const {
    if (scale == 0.0) {
        return 0;
    }
    const double count = double(m_document.loadedVolume().histogram.counts[bin]);
    // Real CT histograms are dominated by air; log(1 + n) lets the tissue bins show.
    const double fraction = m_logarithmic ? std::log1p(count) / std::log1p(scale) : count / scale;
    return int(std::lround(std::min(fraction, 1.0) * kSize));
}

bool TransferFunctionEditor::barIsCut(int bin, double scale) const {
    return scale > 0.0 && double(m_document.loadedVolume().histogram.counts[bin]) > scale;
}

QPoint TransferFunctionEditor::toWidget(int entry, float value) {
    return {entry, int(std::lround((1.0f - value) * kLast))};
}

int TransferFunctionEditor::entryAt(QPoint position) { return std::clamp(position.x(), 0, kLast); }

float TransferFunctionEditor::valueAt(QPoint position) {
    return std::clamp(float(kLast - position.y()) / float(kLast), 0.0f, 1.0f);
}

void TransferFunctionEditor::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), Qt::white);
    // The histogram: one bar per entry, from the bottom up; a bar cut at the top (linear
    // scale) ends in a red mark.
    const double scale = histogramScale();  // once a paint: it sorts the bins
    for (int bin = 0; bin < kSize; ++bin) {
        const int height = barHeight(bin, scale);
        if (height > 0) {
            painter.setPen(QColor(200, 200, 205));
            painter.drawLine(bin, kSize - height, bin, kLast);
        }
        if (barIsCut(bin, scale)) {
            painter.setPen(QColor(220, 40, 40));
            painter.drawLine(bin, 0, bin, kCutMarkHeight);
        }
    }
    // The curves, each in its colour. Where several lie on one line (the ramp has all four on
    // the diagonal) that line is drawn in stripes of their colours in turn, so none hides the
    // others.
    const core::TransferFunction& function = m_document.transferFunction();
    const QColor colours[4] = {Qt::red, QColor(0, 160, 0), Qt::blue, Qt::black};
    painter.setRenderHint(QPainter::Antialiasing);
    for (int entry = 0; entry + 1 < kSize; ++entry) {
        for (int channel = 0; channel < 4; ++channel) {
            if (segmentOwner(function, entry, channel) != channel) {
                continue;
            }
            painter.setPen(QPen(colours[channel], 1.5));
            painter.drawLine(
                toWidget(entry, function.entry(entry)[channel]) + QPointF(0.5, 0.5),
                toWidget(entry + 1, function.entry(entry + 1)[channel]) + QPointF(0.5, 0.5));
        }
    }
}

int TransferFunctionEditor::segmentOwner(const core::TransferFunction& function, int entry,
                                         int channel) {
    // The channels whose segment from `entry` to entry + 1 lands on the same pixels.
    const auto pixelRow = [&](int at, int c) { return toWidget(at, function.entry(at)[c]).y(); };
    int sharing[4];
    int count = 0;
    for (int other = 0; other < 4; ++other) {
        if (pixelRow(entry, other) == pixelRow(entry, channel) &&
            pixelRow(entry + 1, other) == pixelRow(entry + 1, channel)) {
            sharing[count++] = other;
        }
    }
    return sharing[(entry / kStripeEntries) % count];
}

void TransferFunctionEditor::drawTo(QPoint position) {
    const QPoint from = m_lastPosition.value_or(position);
    core::TransferFunction function = m_document.transferFunction();
    function.drawLine(entryAt(from), valueAt(from), entryAt(position), valueAt(position),
                      m_channels);
    m_lastPosition = position;
    m_document.setTransferFunction(function, tr("Draw the transfer function"), m_strokeKey);
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_strokeKey = MergeKey::transferStroke();
        m_lastPosition.reset();
        drawTo(event->position().toPoint());
    }
}

void TransferFunctionEditor::leaveEvent(QEvent* event) {
    QWidget::leaveEvent(event);
    emit hovered(-1);
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
    emit hovered(entryAt(event->position().toPoint()));
    if ((event->buttons() & Qt::LeftButton) && m_lastPosition) {
        drawTo(event->position().toPoint());
    }
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_lastPosition.reset();
    }
}

}  // namespace voxscope::ui
