#include "ui/views/cut_overlay.h"

#include <QLineF>
#include <QPainter>
#include <QPolygonF>

namespace voxscope::ui {

namespace {

const QColor kCropColour(250, 200, 60);
const QColor kClipColour(90, 200, 240);
constexpr double kHandleRadius = 5.0;

}  // namespace

CutOverlay::CutOverlay(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_TranslucentBackground);
}

void CutOverlay::setShape(const std::optional<Shape>& shape) {
    m_shape = shape;
    update();
}

int CutOverlay::handleAt(QPointF point) const {
    if (!m_shape) {
        return -1;
    }
    int nearest = -1;
    double nearestDistance = kGrabPixels;
    const auto consider = [&](int handle, QPointF at) {
        const double distance = QLineF(point, at).length();
        if (distance <= nearestDistance) {
            nearest = handle;
            nearestDistance = distance;
        }
    };
    for (int face = 0; face < 6; ++face) {
        if (const auto& at = m_shape->faces[std::size_t(face)]) {
            consider(face, *at);
        }
    }
    if (m_shape->clipAnchor) {
        consider(kClipHandle, *m_shape->clipAnchor);
    }
    return nearest;
}

void CutOverlay::paintEvent(QPaintEvent*) {
    if (!m_shape) {
        return;
    }
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(kCropColour, 1.5));
    const auto& corners = m_shape->corners;
    for (int corner = 0; corner < 8; ++corner) {
        for (const int bit : {1, 2, 4}) {
            if (!(corner & bit)) {  // each edge once, from its low end
                painter.drawLine(corners[std::size_t(corner)], corners[std::size_t(corner | bit)]);
            }
        }
    }
    for (int face = 0; face < 6; ++face) {
        if (const auto& at = m_shape->faces[std::size_t(face)]) {
            const bool active = m_shape->active == face;
            painter.setBrush(active ? QColor(Qt::white) : kCropColour);
            painter.setPen(QPen(Qt::black, 1));
            const double r = active ? kHandleRadius + 2 : kHandleRadius;
            painter.drawEllipse(*at, r, r);
        }
    }
    if (m_shape->clipAnchor) {
        const QPointF at = *m_shape->clipAnchor;
        painter.setPen(QPen(kClipColour, 2));
        painter.drawLine(at, m_shape->clipNormalEnd);
        const double r = m_shape->active == kClipHandle ? kHandleRadius + 3 : kHandleRadius + 1;
        const QPolygonF diamond{at + QPointF(0, -r), at + QPointF(r, 0), at + QPointF(0, r),
                                at + QPointF(-r, 0)};
        painter.setBrush(m_shape->active == kClipHandle ? QColor(Qt::white) : kClipColour);
        painter.setPen(QPen(Qt::black, 1));
        painter.drawPolygon(diamond);
    }
}

}  // namespace voxscope::ui
