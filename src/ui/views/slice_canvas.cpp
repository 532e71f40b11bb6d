#include "ui/views/slice_canvas.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/scene/patient_placement.h"
#include "ui/scene_document.h"
#include "ui/views/orientation_overlay.h"

namespace voxscope::ui {

namespace {

constexpr int kMarginPixels = 8;

}  // namespace

SliceCanvas::SliceCanvas(SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    setObjectName("sliceCanvas");
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    hide();
    connect(&m_document, &SceneDocument::volumeChanged, this, &SliceCanvas::volumeChanged);
}

void SliceCanvas::setAxis(std::optional<core::SliceAxis> axis) {
    m_axis = axis;
    setVisible(axis.has_value());
    if (axis) {
        resample(std::nullopt);
    }
}

void SliceCanvas::volumeChanged() {
    const auto& volume = m_document.loadedVolume().volume;
    if (volume) {
        m_window = core::defaultWindowLevel(*volume);
    }
    if (m_axis) {
        resample(std::nullopt);
    }
}

void SliceCanvas::resample(std::optional<int> index) {
    const auto& volume = m_document.loadedVolume().volume;
    if (!volume || !m_axis) {
        m_stored.clear();
        m_image = QImage();
        update();
        return;
    }
    QElapsedTimer timer;
    timer.start();
    m_plane = core::slicePlane(*volume, *m_axis, {index, {}, {}});
    m_stored = core::sampleSlice(*volume, m_plane);
    remap();
    m_lastSliceMs = double(timer.nsecsElapsed()) / 1e6;
}

void SliceCanvas::remap() {
    const auto& volume = m_document.loadedVolume().volume;
    if (!volume || m_stored.empty()) {
        return;
    }
    const core::Image grey = core::sliceImage(*volume, m_plane, m_stored, m_window);
    m_image = QImage(grey.width, grey.height, QImage::Format_Grayscale8);
    for (int row = 0; row < grey.height; ++row) {
        uchar* line = m_image.scanLine(row);
        for (int column = 0; column < grey.width; ++column) {
            line[column] = core::toByte(grey.at(column, row).r);
        }
    }
    update();
}

void SliceCanvas::step(int slices) {
    if (!m_axis || m_stored.empty()) {
        return;
    }
    const int next = std::clamp(m_plane.index + slices, 0, m_plane.count - 1);
    if (next != m_plane.index) {
        resample(next);
    }
}

void SliceCanvas::setWindowLevel(core::WindowLevel window) {
    m_window = {std::max(window.width, 1e-6), window.level};
    remap();
}

QRectF SliceCanvas::imageRect() const {
    if (m_image.isNull()) {
        return {};
    }
    // Pixels are glm::length(column) by glm::length(row) mm.
    const double w = m_image.width() * glm::length(m_plane.column);
    const double h = m_image.height() * glm::length(m_plane.row);
    const double scale = std::min(width() / w, height() / h);
    const QSizeF size(w * scale, h * scale);
    return {QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size};
}

std::optional<double> SliceCanvas::valueAt(QPointF point) const {
    const QRectF rect = imageRect();
    if (rect.isEmpty() || !rect.contains(point)) {
        return std::nullopt;
    }
    const int column =
        std::min(int((point.x() - rect.left()) / rect.width() * m_plane.width), m_plane.width - 1);
    const int row = std::min(int((point.y() - rect.top()) / rect.height() * m_plane.height),
                             m_plane.height - 1);
    const float stored = m_stored[std::size_t(row) * std::size_t(m_plane.width) + column];
    if (std::isnan(stored)) {
        return std::nullopt;
    }
    return m_document.loadedVolume().volume->units().value(stored);
}

QString SliceCanvas::cornerText() const {
    if (!m_axis || m_stored.empty()) {
        return {};
    }
    // Whole numbers where the values are large (HU, 16-bit), three digits where they are not.
    const auto number = [](double value) {
        return std::abs(value) >= 100.0 ? QString::number(value, 'f', 0)
                                        : QString::number(value, 'g', 3);
    };
    return tr("%1 %2 of %3, %4 mm\nW %5  L %6")
        .arg(QString::fromLatin1(core::sliceAxisName(*m_axis)))
        .arg(m_plane.index + 1)
        .arg(m_plane.count)
        .arg(m_plane.position, 0, 'f', 1)
        .arg(number(m_window.width), number(m_window.level));
}

void SliceCanvas::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), Qt::black);
    if (m_image.isNull()) {
        return;
    }
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(imageRect(), m_image);
    painter.setPen(QColor(230, 230, 230));
    painter.drawText(rect().adjusted(kMarginPixels, 0, -kMarginPixels, -kMarginPixels),
                     Qt::AlignLeft | Qt::AlignBottom, cornerText());
    const auto& volume = m_document.loadedVolume().volume;
    if (!volume || !volume->patient()) {
        return;  // a raw file has no patient to point to
    }
    const glm::dvec3 right = glm::normalize(m_plane.column), down = glm::normalize(m_plane.row);
    const std::array<glm::dvec3, 4> directions{-right, right, -down, down};
    std::array<QString, 4> letters;
    for (std::size_t edge = 0; edge < 4; ++edge) {
        letters[edge] = QString::fromStdString(
            core::patientDirectionLetters(glm::vec3(core::worldFromLps() * directions[edge])));
    }
    // The bottom letter sits above the corner text's two lines.
    drawEdgeLetters(painter, size(), letters, kMarginPixels + 2 * painter.fontMetrics().height());
}

void SliceCanvas::wheelEvent(QWheelEvent* event) {
    const int notches = event->angleDelta().y() / 120;
    step(notches);
    event->accept();
}

void SliceCanvas::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_PageUp || event->key() == Qt::Key_Up) {
        step(1);
    } else if (event->key() == Qt::Key_PageDown || event->key() == Qt::Key_Down) {
        step(-1);
    } else {
        QWidget::keyPressEvent(event);
    }
}

void SliceCanvas::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_dragFrom = event->position();
        m_dragStart = m_window;
    }
}

void SliceCanvas::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragFrom && (event->buttons() & Qt::LeftButton)) {
        // A full drag across the view spans the volume's whole range, as in Slicer.
        const auto& volume = m_document.loadedVolume().volume;
        const double range = volume ? core::defaultWindowLevel(*volume).width : 1.0;
        const QPointF travel = event->position() - *m_dragFrom;
        setWindowLevel({m_dragStart.width + travel.x() / std::max(width(), 1) * range,
                        m_dragStart.level - travel.y() / std::max(height(), 1) * range});
    }
}

}  // namespace voxscope::ui
