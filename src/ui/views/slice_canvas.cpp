#include "ui/views/slice_canvas.h"

#include <QElapsedTimer>
#include <QPainter>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/cpu/slice_image.h"
#include "core/scene/patient_placement.h"
#include "ui/views/orientation_overlay.h"
#include "ui/views/slice_colours.h"

namespace voxscope::ui {

namespace {

constexpr int kMarginPixels = 8;
// Pixels of the crosshair's gap around its point, so that the point itself stays visible.
constexpr double kCrosshairGap = 6.0;

// Whole numbers where the values are large (HU, 16-bit), three digits where they are not.
QString number(double value) {
    return std::abs(value) >= 100.0 ? QString::number(value, 'f', 0)
                                    : QString::number(value, 'g', 3);
}

QString triple(glm::dvec3 v, int decimals) {
    return QString("(%1, %2, %3)")
        .arg(v.x, 0, 'f', decimals)
        .arg(v.y, 0, 'f', decimals)
        .arg(v.z, 0, 'f', decimals);
}

}  // namespace

SliceCanvas::SliceCanvas(QWidget* parent) : ViewSurface(parent) {
    setObjectName("sliceCanvas");
    // Hovering moves reach the view through this surface (the status bar's probe).
    setMouseTracking(true);
    hide();
}

void SliceCanvas::draw(core::SliceFrame frame) {
    const bool colours =
        frame.window != m_frame.window ||
        frame.throughTransferFunction != m_frame.throughTransferFunction ||
        (frame.throughTransferFunction && (frame.transferVersion != m_frame.transferVersion ||
                                           frame.valueDomain != m_frame.valueDomain));
    setVisible(frame.axis.has_value());
    if (!frame.volume || !frame.axis) {
        m_frame = std::move(frame);
        m_stored.clear();
        m_image = QImage();
        update();
        return;
    }
    QElapsedTimer timer;
    timer.start();
    const bool resampled = resample(frame);
    m_frame = std::move(frame);
    if (resampled || colours) {
        remap();
        m_lastSliceMs = double(timer.nsecsElapsed()) / 1e6;
    }
    update();
}

bool SliceCanvas::resample(const core::SliceFrame& frame) {
    const core::SlicePlane& plane = frame.plane;
    const core::SlicePlane& shown = m_frame.plane;
    const bool samePlane = !m_stored.empty() && frame.volume == m_frame.volume &&
                           frame.volumeVersion == m_frame.volumeVersion &&
                           plane.index == shown.index && plane.normal == shown.normal &&
                           plane.origin == shown.origin;
    if (samePlane) {
        return false;
    }
    m_stored = core::sampleSlice(*frame.volume, plane);
    return true;
}

void SliceCanvas::remap() {
    const core::Volume& volume = *m_frame.volume;
    const core::Image picture =
        m_frame.throughTransferFunction
            ? core::sliceImage(volume, m_frame.plane, m_stored, m_frame.transferFunction,
                               m_frame.valueDomain)
            : core::sliceImage(volume, m_frame.plane, m_stored, m_frame.window);
    m_image = QImage(picture.width, picture.height, QImage::Format_RGB32);
    for (int row = 0; row < picture.height; ++row) {
        auto* line = reinterpret_cast<QRgb*>(m_image.scanLine(row));
        for (int column = 0; column < picture.width; ++column) {
            const glm::vec4& colour = picture.at(column, row);
            line[column] =
                qRgb(core::toByte(colour.r), core::toByte(colour.g), core::toByte(colour.b));
        }
    }
}

QRectF SliceCanvas::imageRect() const {
    if (m_image.isNull()) {
        return {};
    }
    // Pixels are glm::length(column) by glm::length(row) mm.
    const double w = m_image.width() * glm::length(m_frame.plane.column);
    const double h = m_image.height() * glm::length(m_frame.plane.row);
    const double scale = std::min(width() / w, height() / h);
    const QSizeF size(w * scale, h * scale);
    return {QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size};
}

glm::dvec2 SliceCanvas::pixelAt(QPointF point) const {
    const QRectF rect = imageRect();
    if (rect.isEmpty()) {
        return glm::dvec2(0.0);
    }
    return {(point.x() - rect.left()) / rect.width() * m_frame.plane.width - 0.5,
            (point.y() - rect.top()) / rect.height() * m_frame.plane.height - 0.5};
}

QPointF SliceCanvas::widgetAt(glm::dvec2 pixel) const {
    const QRectF rect = imageRect();
    return {rect.left() + (pixel.x + 0.5) / m_frame.plane.width * rect.width(),
            rect.top() + (pixel.y + 0.5) / m_frame.plane.height * rect.height()};
}

std::optional<double> SliceCanvas::valueAt(QPointF point) const {
    const QRectF rect = imageRect();
    if (rect.isEmpty() || !rect.contains(point)) {
        return std::nullopt;
    }
    const glm::dvec2 pixel = pixelAt(point);
    const int column = std::clamp(int(std::lround(pixel.x)), 0, m_frame.plane.width - 1);
    const int row = std::clamp(int(std::lround(pixel.y)), 0, m_frame.plane.height - 1);
    const float stored = m_stored[std::size_t(row) * std::size_t(m_frame.plane.width) + column];
    if (std::isnan(stored)) {
        return std::nullopt;
    }
    return m_frame.volume->units().value(stored);
}

bool SliceCanvas::shows(QPointF point) const { return hasSlice() && imageRect().contains(point); }

QString SliceCanvas::probeText(QPointF point) const {
    const auto& volume = m_frame.volume;
    if (!volume || m_stored.empty() || !imageRect().contains(point)) {
        return {};
    }
    const glm::dvec3 patient = core::patientAtPixel(m_frame.plane, pixelAt(point));
    const glm::ivec3 voxel(glm::round(core::voxelAtPatient(*volume, patient)));
    if (glm::any(glm::lessThan(voxel, glm::ivec3(0))) ||
        glm::any(glm::greaterThanEqual(voxel, volume->dims()))) {
        return {};
    }
    const double value = volume->units().value(volume->at(voxel.x, voxel.y, voxel.z));
    return tr("value %1  voxel (%2, %3, %4)  %5 %6 mm")
        .arg(number(value))
        .arg(voxel.x)
        .arg(voxel.y)
        .arg(voxel.z)
        .arg(volume->patient() ? tr("LPS") : tr("at"))
        .arg(triple(core::patientAtVoxel(*volume, glm::dvec3(voxel)), 1));
}

std::optional<double> SliceCanvas::rulerMm() const {
    if (!m_frame.ruler) {
        return std::nullopt;
    }
    return glm::distance(core::patientAtPixel(m_frame.plane, m_frame.ruler->first),
                         core::patientAtPixel(m_frame.plane, m_frame.ruler->second));
}

QString SliceCanvas::cornerText() const {
    if (!m_frame.axis || m_stored.empty()) {
        return {};
    }
    const core::WindowLevel window = windowLevel();
    const QString shading = m_frame.throughTransferFunction
                                ? tr("through the transfer function")
                                : tr("W %1  L %2").arg(number(window.width), number(window.level));
    return tr("%1 %2 of %3, %4 mm\n%5")
        .arg(QString::fromLatin1(core::sliceAxisName(*m_frame.axis)))
        .arg(m_frame.plane.index + 1)
        .arg(m_frame.plane.count)
        .arg(m_frame.plane.position, 0, 'f', 1)
        .arg(shading);
}

void SliceCanvas::paintCrosshair(QPainter& painter) const {
    const auto& crosshair = m_frame.crosshair;
    if (!crosshair) {
        return;
    }
    const QRectF rect = imageRect();
    const QPointF at = widgetAt(core::pixelAtPatient(m_frame.plane, *crosshair));
    // Each line is where another plane meets this one, in that plane's colour: the vertical
    // line's plane faces across, the horizontal one's faces down.
    painter.setPen(QPen(sliceColour(m_frame.plane.column), 1.0));
    painter.drawLine(QPointF(at.x(), rect.top()), QPointF(at.x(), at.y() - kCrosshairGap));
    painter.drawLine(QPointF(at.x(), at.y() + kCrosshairGap), QPointF(at.x(), rect.bottom()));
    painter.setPen(QPen(sliceColour(m_frame.plane.row), 1.0));
    painter.drawLine(QPointF(rect.left(), at.y()), QPointF(at.x() - kCrosshairGap, at.y()));
    painter.drawLine(QPointF(at.x() + kCrosshairGap, at.y()), QPointF(rect.right(), at.y()));
}

void SliceCanvas::paintRuler(QPainter& painter) const {
    if (!m_frame.ruler) {
        return;
    }
    const QPointF from = widgetAt(m_frame.ruler->first), to = widgetAt(m_frame.ruler->second);
    painter.setPen(QPen(QColor(255, 220, 80), 1.5));
    painter.drawLine(from, to);
    for (const QPointF end : {from, to}) {
        painter.drawEllipse(end, 2.5, 2.5);
    }
    // Beside the end the drag reached, kept inside the view.
    const QString text = tr("%1 mm").arg(*rulerMm(), 0, 'f', 1);
    QRectF label(QPointF(), QSizeF(painter.fontMetrics().horizontalAdvance(text) + 4,
                                   painter.fontMetrics().height()));
    label.moveBottomLeft(to + QPointF(6, -4));
    label.moveLeft(std::clamp(label.left(), 0.0, std::max(0.0, width() - label.width())));
    label.moveTop(std::clamp(label.top(), 0.0, std::max(0.0, height() - label.height())));
    painter.drawText(label, Qt::AlignCenter, text);
}

void SliceCanvas::paintEdgeLetters(QPainter& painter) const {
    if (!m_frame.volume->patient()) {
        return;  // a raw file has no patient to point to
    }
    const core::SlicePlane& plane = m_frame.plane;
    const glm::dvec3 right = glm::normalize(plane.column), down = glm::normalize(plane.row);
    const std::array<glm::dvec3, 4> directions{-right, right, -down, down};
    std::array<QString, 4> letters;
    for (std::size_t edge = 0; edge < 4; ++edge) {
        letters[edge] = QString::fromStdString(
            core::patientDirectionLetters(glm::vec3(core::worldFromLps() * directions[edge])));
    }
    // The bottom letter sits above the corner text's two lines.
    drawEdgeLetters(painter, size(), letters, kMarginPixels + 2 * painter.fontMetrics().height());
}

void SliceCanvas::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), Qt::black);
    if (m_image.isNull()) {
        return;
    }
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(imageRect(), m_image);
    painter.setRenderHint(QPainter::Antialiasing);
    paintCrosshair(painter);
    paintRuler(painter);
    // The plane's own colour along the top edge, as the 3D view outlines it.
    painter.fillRect(QRectF(0, 0, width(), 3), sliceColour(m_frame.plane.normal));
    painter.setPen(QColor(230, 230, 230));
    painter.drawText(rect().adjusted(kMarginPixels, 0, -kMarginPixels, -kMarginPixels),
                     Qt::AlignLeft | Qt::AlignBottom, cornerText());
    paintEdgeLetters(painter);
}

}  // namespace voxscope::ui
