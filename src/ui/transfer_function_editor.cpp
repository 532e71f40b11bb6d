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
    connect(&m_document, &SceneDocument::transferFunctionChanged, this,
            qOverload<>(&TransferFunctionEditor::update));
    connect(&m_document, &SceneDocument::volumeChanged, this,
            qOverload<>(&TransferFunctionEditor::update));
}

void TransferFunctionEditor::setLogarithmic(bool logarithmic) {
    m_logarithmic = logarithmic;
    update();
}

int TransferFunctionEditor::barHeight(int bin) const {
    const auto& counts = m_document.loadedVolume().histogram.counts;
    const double largest = double(*std::max_element(counts.begin(), counts.end()));
    if (largest == 0.0) {
        return 0;
    }
    const double count = double(counts[bin]);
    // Real CT histograms are dominated by air; log(1 + n) lets the tissue bins show.
    const double fraction =
        m_logarithmic ? std::log1p(count) / std::log1p(largest) : count / largest;
    return int(std::lround(fraction * kSize));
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
    // The histogram: one bar per entry, from the bottom up.
    painter.setPen(QColor(200, 200, 205));
    for (int bin = 0; bin < kSize; ++bin) {
        const int height = barHeight(bin);
        if (height > 0) {
            painter.drawLine(bin, kSize - height, bin, kLast);
        }
    }
    // The curves, alpha last so that it stays visible on top.
    const core::TransferFunction& function = m_document.transferFunction();
    const QColor colours[4] = {Qt::red, QColor(0, 160, 0), Qt::blue, Qt::black};
    painter.setRenderHint(QPainter::Antialiasing);
    for (int channel = 0; channel < 4; ++channel) {
        QPainterPath path;
        for (int entry = 0; entry < kSize; ++entry) {
            const QPointF point =
                toWidget(entry, function.entry(entry)[channel]) + QPointF(0.5, 0.5);
            entry == 0 ? path.moveTo(point) : path.lineTo(point);
        }
        painter.setPen(QPen(colours[channel], 1.5));
        painter.drawPath(path);
    }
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

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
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
