#include "ui/panels/iso_value_slider.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace voxscope::ui {

IsoValueSlider::IsoValueSlider(QWidget* parent) : QWidget(parent) {
    setObjectName("isoValueSlider");
    setCursor(Qt::SizeHorCursor);
    setToolTip(tr("Iso value: click or drag over the histogram"));
}

void IsoValueSlider::setHistogram(const core::Histogram& histogram, double low, double high) {
    m_histogram = histogram;
    m_low = low;
    m_high = high > low ? high : low + 1.0;
    update();
}

void IsoValueSlider::setValue(double value) {
    m_value = value;
    update();
}

// Bin i is drawn over columns [i w / 256, (i + 1) w / 256) and holds the values nearest to
// entry i, which sits at low + i / 255 (high - low): the column's centre in entry units, then
// that entry's value.
double IsoValueSlider::valueAt(int x) const {
    const double bins = double(core::kTransferEntryCount);
    const double entry = (x + 0.5) * bins / std::max(width(), 1) - 0.5;
    const double fraction = std::clamp(entry / (bins - 1.0), 0.0, 1.0);
    return m_low + fraction * (m_high - m_low);
}

int IsoValueSlider::columnOf(double value) const {
    const double bins = double(core::kTransferEntryCount);
    const double entry = std::clamp((value - m_low) / (m_high - m_low), 0.0, 1.0) * (bins - 1.0);
    return std::min(int(std::floor((entry + 0.5) * width() / bins)), width() - 1);
}

void IsoValueSlider::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    const double largest = double(m_histogram.largestCount());
    if (largest > 0.0) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(palette().mid());
        const int bins = int(m_histogram.counts.size());
        for (int bin = 0; bin < bins; ++bin) {
            const double fraction =
                std::log1p(double(m_histogram.counts[std::size_t(bin)])) / std::log1p(largest);
            const int left = bin * width() / bins;
            const int right = (bin + 1) * width() / bins;
            const int bar = int(std::lround(fraction * height()));
            painter.drawRect(left, height() - bar, std::max(right - left, 1), bar);
        }
    }
    painter.setPen(QPen(palette().highlight(), 2));
    const int x = columnOf(m_value);
    painter.drawLine(x, 0, x, height());
}

void IsoValueSlider::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        drag(int(event->position().x()), true);
    }
}

void IsoValueSlider::mouseMoveEvent(QMouseEvent* event) {
    if (event->buttons() & Qt::LeftButton) {
        drag(int(event->position().x()), false);
    }
}

void IsoValueSlider::drag(int x, bool pressed) {
    setValue(valueAt(x));
    emit valueDragged(m_value, pressed);
}

}  // namespace voxscope::ui
