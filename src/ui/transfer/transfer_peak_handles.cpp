#include "ui/transfer/transfer_peak_handles.h"

#include <QLineF>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "ui/document/scene_document.h"

namespace voxscope::ui {

namespace {
constexpr double kLastEntry = core::kTransferEntryCount - 1;
}  // namespace

TransferPeakHandles::TransferPeakHandles(SceneDocument& document, EditorAxes axes)
    : m_document(document), m_axes(std::move(axes)) {}

double TransferPeakHandles::valueAtX(double x) const {
    const core::DataRange range = m_document.transferRange();
    return range.low + (range.high - range.low) * m_axes.entryPositionAt(x) / kLastEntry;
}

double TransferPeakHandles::xOfValue(double value) const {
    const core::DataRange range = m_document.transferRange();
    const double span = range.high - range.low;
    return m_axes.xOfEntry(span != 0.0 ? (value - range.low) / span * kLastEntry : 0.0) + 0.5;
}

QPointF TransferPeakHandles::position(std::size_t index) const {
    const core::TransferPeak& peak = m_document.transferPeaks().at(index);
    // The same pixel rows as the curves (TransferFunctionEditor::toWidget).
    return {xOfValue(peak.centre), (1.0 - double(peak.colour.a)) * m_axes.bottomRow + 0.5};
}

std::optional<std::size_t> TransferPeakHandles::hit(QPointF point) const {
    const std::size_t count = m_document.transferPeaks().size();
    for (std::size_t i = count; i-- > 0;) {
        if (QLineF(position(i), point).length() <= kHitRadius) {
            return i;
        }
    }
    return std::nullopt;
}

void TransferPeakHandles::paint(QPainter& painter) const {
    painter.setRenderHint(QPainter::Antialiasing);
    const core::TransferPeaks& peaks = m_document.transferPeaks();
    for (std::size_t i = 0; i < peaks.size(); ++i) {
        const core::TransferPeak& peak = peaks[i];
        const QPointF at = position(i);
        const QColor colour = QColor::fromRgbF(peak.colour.r, peak.colour.g, peak.colour.b);
        // One width either side of the centre, at the dot's height: what Shift+drag changes.
        painter.setPen(QPen(colour.darker(130), 1.0));
        painter.drawLine(QPointF(xOfValue(peak.centre - peak.width), at.y()),
                         QPointF(xOfValue(peak.centre + peak.width), at.y()));
        const bool active = m_drag && m_drag->index == i;
        painter.setPen(QPen(active ? Qt::black : QColor(40, 40, 40), active ? 2.0 : 1.0));
        painter.setBrush(colour);
        painter.drawEllipse(at, kDotRadius, kDotRadius);
    }
    painter.setBrush(Qt::NoBrush);
}

bool TransferPeakHandles::press(QPointF point, bool changeWidth) {
    const std::optional<std::size_t> index = hit(point);
    if (!index) {
        return false;
    }
    m_drag = Drag{*index,      m_document.transferPeaks()[*index], position(*index) - point, point,
                  changeWidth, MergeKey::transferPeakDrag()};
    return true;
}

void TransferPeakHandles::drag(QPointF point) {
    if (!m_drag || m_drag->index >= m_document.transferPeaks().size()) {
        return;
    }
    core::TransferPeak peak = m_drag->start;
    if (m_drag->changeWidth) {
        // Right widens, left narrows, by the data the mouse travelled across.
        peak.width += valueAtX(point.x()) - valueAtX(m_drag->pressAt.x());
    } else {
        const core::DataRange range = m_document.transferRange();
        const QPointF dot = point + m_drag->grabOffset;
        peak.centre = std::clamp(valueAtX(dot.x() - 0.5), std::min(range.low, range.high),
                                 std::max(range.low, range.high));
        peak.colour.a = float(std::clamp(1.0 - (dot.y() - 0.5) / m_axes.bottomRow, 0.0, 1.0));
    }
    m_document.setTransferPeak(m_drag->index, peak, m_drag->mergeKey);
}

bool TransferPeakHandles::wheel(QPointF point, double notches) {
    const std::optional<std::size_t> index = hit(point);
    if (!index) {
        return false;
    }
    if (index != m_wheelPeak) {
        m_wheelPeak = index;
        m_wheelKey = MergeKey::transferPeakDrag();
    }
    core::TransferPeak peak = m_document.transferPeaks()[*index];
    peak.width *= std::pow(kWheelWidthFactor, notches);
    m_document.setTransferPeak(*index, peak, m_wheelKey);
    return true;
}

bool TransferPeakHandles::removeAt(QPointF point) {
    const std::optional<std::size_t> index = hit(point);
    if (!index) {
        return false;
    }
    m_drag.reset();
    m_wheelPeak.reset();
    m_document.removeTransferPeak(*index);
    return true;
}

}  // namespace voxscope::ui
