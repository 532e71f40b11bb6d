#include "ui/views/orientation_overlay.h"

#include <QPainter>
#include <algorithm>
#include <array>
#include <glm/geometric.hpp>

#include "core/scene/patient_placement.h"

namespace voxscope::ui {

namespace {

constexpr int kMarkerRadius = 34;  // pixels from the marker's centre to an axis end
constexpr int kMarginPixels = 8;

}  // namespace

void drawEdgeLetters(QPainter& painter, QSize size, const std::array<QString, 4>& letters,
                     int bottomMargin) {
    painter.save();
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const int w = size.width(), h = size.height(), m = kMarginPixels;
    const std::array<QRect, 4> boxes{QRect(m, 0, 40, h), QRect(w - 40 - m, 0, 40, h),
                                     QRect(0, m + 18, w, 20),
                                     QRect(0, h - 20 - bottomMargin, w, 20)};
    const std::array<int, 4> alignment{
        Qt::AlignLeft | Qt::AlignVCenter, Qt::AlignRight | Qt::AlignVCenter,
        Qt::AlignHCenter | Qt::AlignTop, Qt::AlignHCenter | Qt::AlignBottom};
    // A dark outline under the yellow: on a bright slice (bone, a T1's fat) the letters would
    // otherwise vanish into it.
    const std::array<QPoint, 8> outline{QPoint(-1, -1), QPoint(0, -1), QPoint(1, -1), QPoint(-1, 0),
                                        QPoint(1, 0),   QPoint(-1, 1), QPoint(0, 1),  QPoint(1, 1)};
    for (std::size_t edge = 0; edge < 4; ++edge) {
        painter.setPen(QColor(20, 20, 20));
        for (const QPoint offset : outline) {
            painter.drawText(boxes[edge].translated(offset), alignment[edge], letters[edge]);
        }
        painter.setPen(QColor(240, 220, 120));
        painter.drawText(boxes[edge], alignment[edge], letters[edge]);
    }
    painter.restore();
}

OrientationOverlay::OrientationOverlay(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_TranslucentBackground);
}

void OrientationOverlay::setView(const core::ViewCamera& camera, bool patient) {
    const glm::mat3 viewFromWorld(camera.viewMatrix());
    const bool perspective = camera.kind == core::ViewKind::Perspective;
    if (viewFromWorld == m_viewFromWorld && perspective == m_perspective && patient == m_patient) {
        return;
    }
    m_viewFromWorld = viewFromWorld;
    m_perspective = perspective;
    m_patient = patient;
    update();
}

QString OrientationOverlay::edgeLetters(int edge) const {
    if (m_perspective || !m_patient) {
        return {};
    }
    // Rows of the view rotation: the world directions of the screen's right and up.
    const glm::mat3 worldFromView = glm::transpose(m_viewFromWorld);
    const glm::vec3 right = worldFromView[0], up = worldFromView[1];
    const std::array<glm::vec3, 4> directions{-right, right, up, -up};
    return QString::fromStdString(core::patientDirectionLetters(directions[std::size_t(edge)]));
}

void OrientationOverlay::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    if (m_perspective) {
        paintMarker(painter);
    } else {
        paintEdgeLetters(painter);
    }
}

void OrientationOverlay::paintMarker(QPainter& painter) const {
    struct Axis {
        glm::vec3 inView;
        QColor colour;
        QString label;
    };
    std::array<Axis, 3> axes{{
        {m_viewFromWorld[0], QColor(230, 80, 70), m_patient ? tr("L") : tr("X")},
        {m_viewFromWorld[1], QColor(90, 200, 90), m_patient ? tr("S") : tr("Y")},
        {m_viewFromWorld[2], QColor(90, 140, 240), m_patient ? tr("A") : tr("Z")},
    }};
    // Farthest first, so the axes towards the viewer are drawn over the others.
    std::sort(axes.begin(), axes.end(),
              [](const Axis& a, const Axis& b) { return a.inView.z < b.inView.z; });
    const QPointF centre(kMarginPixels + kMarkerRadius + 6,
                         height() - kMarginPixels - kMarkerRadius - 6);
    for (const Axis& axis : axes) {
        const QPointF end = centre + QPointF(axis.inView.x, -axis.inView.y) * double(kMarkerRadius);
        const bool away = axis.inView.z < -0.3f;  // pointing into the screen: dimmed
        QColor colour = axis.colour;
        colour.setAlpha(away ? 120 : 255);
        painter.setPen(QPen(colour, 2.5));
        painter.drawLine(centre, end);
        const QPointF direction = end - centre;
        const QPointF labelAt = centre + direction * 1.3;
        painter.drawText(QRectF(labelAt - QPointF(8, 8), QSizeF(16, 16)), Qt::AlignCenter,
                         axis.label);
    }
}

void OrientationOverlay::paintEdgeLetters(QPainter& painter) const {
    drawEdgeLetters(painter, size(),
                    {edgeLetters(0), edgeLetters(1), edgeLetters(2), edgeLetters(3)},
                    kMarginPixels);
}

}  // namespace voxscope::ui
