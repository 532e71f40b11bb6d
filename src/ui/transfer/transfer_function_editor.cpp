#include "ui/transfer/transfer_function_editor.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/document/scene_document.h"

namespace voxscope::ui {

namespace {

constexpr int kLast = TransferFunctionEditor::kSize - 1;

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    setFixedSize(kSize, kSize);
    setCursor(Qt::CrossCursor);
    setMouseTracking(true);          // the panel's readout follows the mouse
    setFocusPolicy(Qt::ClickFocus);  // Delete over a peak's handle
    connect(&m_document, &SceneDocument::transferFunctionChanged, this,
            qOverload<>(&TransferFunctionEditor::update));
    connect(&m_document, &SceneDocument::volumeChanged, this, &TransferFunctionEditor::resetZoom);
}

double TransferFunctionEditor::entryPositionAt(double x) const {
    return m_viewStart + x * (m_viewEnd - m_viewStart) / kLast;
}

double TransferFunctionEditor::xOfEntry(double entryPosition) const {
    return (entryPosition - m_viewStart) * kLast / (m_viewEnd - m_viewStart);
}

void TransferFunctionEditor::setView(double start, double end) {
    const double span = std::clamp(end - start, kMinViewEntries, kLastEntry);
    start = std::clamp(start, 0.0, kLastEntry - span);
    if (start == m_viewStart && start + span == m_viewEnd) {
        return;
    }
    m_viewStart = start;
    m_viewEnd = start + span;
    update();
    emit viewChanged();
}

void TransferFunctionEditor::zoomAt(double x, double factor) {
    const double anchor = entryPositionAt(x);
    const double span = std::clamp((m_viewEnd - m_viewStart) / factor, kMinViewEntries, kLastEntry);
    const double start = anchor - x / kLast * span;
    setView(start, start + span);
}

void TransferFunctionEditor::pan(double pixels) {
    const double entries = pixels * (m_viewEnd - m_viewStart) / kLast;
    setView(m_viewStart + entries, m_viewEnd + entries);
}

void TransferFunctionEditor::resetZoom() { setView(0.0, kLastEntry); }

const core::Histogram& TransferFunctionEditor::shownHistogram() const {
    const LoadedVolume& loaded = m_document.loadedVolume();
    if (!loaded.volume) {
        return loaded.histogram;
    }
    // One bar a pixel: where the view is not the loader's domain (zoomed, or a range set), the
    // values in view are counted again: one pass over the volume when the view or the data
    // changed, not at every paint.
    const core::ValueDomain domain = m_document.valueDomain();
    const auto storedAt = [&](double entry) {
        return float(domain.low + (domain.high - domain.low) * entry / kLastEntry);
    };
    const core::ValueDomain view =
        isZoomed() ? core::ValueDomain{storedAt(m_viewStart), storedAt(m_viewEnd)} : domain;
    if (view == loaded.histogram.domain) {
        return loaded.histogram;
    }
    if (!(m_viewHistogram.domain == view) || m_viewHistogramVolume != m_document.volumeVersion()) {
        m_viewHistogram = core::computeHistogram(*loaded.volume, view, core::OutsideValues::Skip);
        m_viewHistogramVolume = m_document.volumeVersion();
    }
    return m_viewHistogram;
}

void TransferFunctionEditor::setLogarithmic(bool logarithmic) {
    m_logarithmic = logarithmic;
    update();
}

double TransferFunctionEditor::histogramScale() const {
    const auto& counts = shownHistogram().counts;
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
    const double count = double(shownHistogram().counts[bin]);
    // Real CT histograms are dominated by air; log(1 + n) lets the tissue bins show.
    const double fraction = m_logarithmic ? std::log1p(count) / std::log1p(scale) : count / scale;
    return int(std::lround(std::min(fraction, 1.0) * kSize));
}

bool TransferFunctionEditor::barIsCut(int bin, double scale) const {
    return scale > 0.0 && double(shownHistogram().counts[bin]) > scale;
}

QPoint TransferFunctionEditor::toWidget(int entry, float value) {
    return {entry, int(std::lround((1.0f - value) * kLast))};
}

int TransferFunctionEditor::entryAt(QPoint position) const {
    const double x = std::clamp(double(position.x()), 0.0, double(kLast));
    const int first = int(std::ceil(m_viewStart));
    const int last = int(std::floor(m_viewEnd));
    return std::clamp(int(std::lround(entryPositionAt(x))), first, last);
}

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
    // Zoomed, only the segments that reach into the view, each stretched across it.
    const int firstSegment = std::max(0, int(std::floor(m_viewStart)));
    const int lastSegment = std::min(kSize - 2, int(std::ceil(m_viewEnd)) - 1);
    const auto place = [&](int entry, int channel) {
        return QPointF(xOfEntry(entry) + 0.5,
                       toWidget(entry, function.entry(entry)[channel]).y() + 0.5);
    };
    for (int entry = firstSegment; entry <= lastSegment; ++entry) {
        for (int channel = 0; channel < 4; ++channel) {
            if (segmentOwner(function, entry, channel) != channel) {
                continue;
            }
            painter.setPen(QPen(colours[channel], 1.5));
            painter.drawLine(place(entry, channel), place(entry + 1, channel));
        }
    }
    m_peaks.paint(painter);  // over the curves: the handles are what the mouse grabs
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
    core::TransferFunction function = m_document.baseTransferFunction();
    function.drawLine(entryAt(from), valueAt(from), entryAt(position), valueAt(position),
                      m_channels);
    m_lastPosition = position;
    m_document.setTransferFunction(function, tr("Draw the transfer function"), m_strokeKey);
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton) {
        m_panFrom = event->position().x();
        return;
    }
    if (event->button() == Qt::RightButton) {
        m_peaks.removeAt(event->position());
        return;
    }
    if (event->button() == Qt::LeftButton &&
        m_peaks.press(event->position(), event->modifiers().testFlag(Qt::ShiftModifier))) {
        update();  // the grabbed handle's outline
        return;
    }
    if (event->button() == Qt::LeftButton) {
        m_strokeKey = MergeKey::transferStroke();
        m_lastPosition.reset();
        drawTo(event->position().toPoint());
    }
}

void TransferFunctionEditor::leaveEvent(QEvent* event) {
    QWidget::leaveEvent(event);
    m_hoverAt.reset();
    emit hovered(-1);
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
    emit hovered(entryAt(event->position().toPoint()));
    m_hoverAt = event->position();
    if (m_peaks.dragging()) {
        m_peaks.drag(event->position());
        return;
    }
    setCursor(m_peaks.hit(event->position()) ? Qt::SizeAllCursor : Qt::CrossCursor);
    if ((event->buttons() & Qt::MiddleButton) && m_panFrom) {
        pan(*m_panFrom - event->position().x());  // the function follows the mouse
        m_panFrom = event->position().x();
        return;
    }
    if ((event->buttons() & Qt::LeftButton) && m_lastPosition) {
        drawTo(event->position().toPoint());
    }
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_lastPosition.reset();
        if (m_peaks.dragging()) {
            m_peaks.release();
            update();
        }
    }
    if (event->button() == Qt::MiddleButton) {
        m_panFrom.reset();
    }
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton) {
        resetZoom();
        return;
    }
    mousePressEvent(event);  // a quick second click of a stroke draws as a press does
}

void TransferFunctionEditor::wheelEvent(QWheelEvent* event) {
    // Qt turns Shift+wheel into a horizontal wheel on some platforms: either axis counts.
    const QPoint delta = event->angleDelta();
    const double notches = (delta.y() != 0 ? delta.y() : delta.x()) / 120.0;
    if (notches == 0.0) {
        return;
    }
    if (!(event->modifiers() & Qt::ShiftModifier) && m_peaks.wheel(event->position(), notches)) {
        event->accept();  // the width of the peak under the mouse, not the zoom
        return;
    }
    if (event->modifiers() & Qt::ShiftModifier) {
        pan(-notches * kSize / 8.0);  // wheel down: towards higher values
    } else {
        zoomAt(event->position().x(), std::pow(kWheelZoom, notches));
    }
    event->accept();
}

bool TransferFunctionEditor::event(QEvent* event) {
    // Delete over a peak's handle is the editor's, not the window's (which deletes the node).
    if (event->type() == QEvent::ShortcutOverride) {
        const auto* key = static_cast<QKeyEvent*>(event);
        const bool deletes = key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace;
        if (deletes && m_hoverAt && m_peaks.hit(*m_hoverAt)) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void TransferFunctionEditor::keyPressEvent(QKeyEvent* event) {
    const bool deletes = event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace;
    if (deletes && m_hoverAt && m_peaks.removeAt(*m_hoverAt)) {
        return;
    }
    QWidget::keyPressEvent(event);
}

}  // namespace voxscope::ui
