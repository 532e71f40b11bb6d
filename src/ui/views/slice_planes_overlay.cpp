#include "ui/views/slice_planes_overlay.h"

#include <QPainter>
#include <QPolygonF>

namespace voxscope::ui {

SlicePlanesOverlay::SlicePlanesOverlay(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
}

void SlicePlanesOverlay::setOutlines(std::vector<Outline> outlines) {
    m_outlines = std::move(outlines);
    update();
}

void SlicePlanesOverlay::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    for (const Outline& outline : m_outlines) {
        painter.setPen(QPen(outline.colour, 1.5));
        painter.drawPolygon(QPolygonF(
            {outline.corners[0], outline.corners[1], outline.corners[2], outline.corners[3]}));
    }
}

}  // namespace voxscope::ui
