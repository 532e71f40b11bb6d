#include "ui/views/slice_canvas.h"

#include <QApplication>
#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/cpu/slice_image.h"
#include "core/scene/patient_placement.h"
#include "ui/document/scene_document.h"
#include "ui/views/orientation_overlay.h"
#include "ui/views/slice_colours.h"

namespace voxscope::ui {

namespace {

constexpr int kMarginPixels = 8;
// Pixels of the crosshair's gap around its point, so that the point itself stays visible.
constexpr double kCrosshairGap = 6.0;
// Keys 1-4 are the CT presets while a slice view has focus (the window's 1 and 3 turn the
// perspective camera otherwise); 0 the full range.
constexpr std::array<Qt::Key, 4> kPresetKeys{Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4};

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

SliceCanvas::SliceCanvas(SceneDocument& document, std::size_t view, QWidget* parent)
    : QWidget(parent), m_document(document), m_view(view) {
    setObjectName("sliceCanvas");
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    hide();
    connect(&m_document, &SceneDocument::volumeChanged, this, &SliceCanvas::sync);
    connect(&m_document, &SceneDocument::sliceViewsChanged, this, &SliceCanvas::sync);
    connect(&m_document, &SceneDocument::sliceDisplayChanged, this, &SliceCanvas::remap);
    connect(&m_document, &SceneDocument::transferFunctionChanged, this, [this] {
        if (m_document.slices().display.throughTransferFunction) {
            remap();
        }
    });
    connect(&m_document, &SceneDocument::crosshairChanged, this, [this] {
        const auto& volume = m_document.loadedVolume().volume;
        const auto& crosshair = m_document.slices().crosshair;
        if (volume && m_axis && crosshair) {
            const core::SlicePlane through = core::slicePlaneThrough(*volume, *m_axis, *crosshair);
            m_document.setSliceView(m_view, {m_axis, through.position});
        }
        update();  // the crosshair's lines
    });
}

void SliceCanvas::sync() {
    const core::SliceViewChoice& choice = m_document.slices().views[m_view];
    const auto& volume = m_document.loadedVolume().volume;
    if (choice.axis != m_axis) {
        m_ruler.reset();  // measured on another plane
    }
    m_axis = choice.axis;
    setVisible(m_axis.has_value());
    if (!volume || !m_axis) {
        m_stored.clear();
        m_image = QImage();
        update();
        return;
    }
    const core::SlicePlane plane = core::slicePlaneAt(*volume, *m_axis, choice.positionMm);
    const bool samePlane = !m_stored.empty() && m_sampledVersion == m_document.volumeVersion() &&
                           plane.index == m_plane.index && plane.normal == m_plane.normal &&
                           plane.origin == m_plane.origin;
    if (samePlane) {
        return;
    }
    QElapsedTimer timer;
    timer.start();
    m_plane = plane;
    m_sampledVersion = m_document.volumeVersion();
    m_stored = core::sampleSlice(*volume, m_plane);
    remap();
    m_lastSliceMs = double(timer.nsecsElapsed()) / 1e6;
}

void SliceCanvas::remap() {
    const auto& volume = m_document.loadedVolume().volume;
    if (!volume || m_stored.empty()) {
        return;
    }
    const core::SliceDisplay& display = m_document.slices().display;
    const core::Image picture =
        display.throughTransferFunction
            ? core::sliceImage(*volume, m_plane, m_stored, m_document.transferFunction(),
                               m_document.valueDomain())
            : core::sliceImage(*volume, m_plane, m_stored, windowLevel());
    m_image = QImage(picture.width, picture.height, QImage::Format_RGB32);
    for (int row = 0; row < picture.height; ++row) {
        auto* line = reinterpret_cast<QRgb*>(m_image.scanLine(row));
        for (int column = 0; column < picture.width; ++column) {
            const glm::vec4& colour = picture.at(column, row);
            line[column] =
                qRgb(core::toByte(colour.r), core::toByte(colour.g), core::toByte(colour.b));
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
        m_document.setSliceView(m_view,
                                {m_axis, m_plane.position + (next - m_plane.index) * m_plane.step});
    }
}

core::WindowLevel SliceCanvas::windowLevel() const { return m_document.sliceWindow(); }

void SliceCanvas::setWindowLevel(core::WindowLevel window, MergeKey mergeKey) {
    core::SliceDisplay display = m_document.slices().display;
    display.window = core::WindowLevel{std::max(window.width, 1e-6), window.level};
    m_document.setSliceDisplay(display, mergeKey);
}

const std::vector<SliceCanvas::Preset>& SliceCanvas::ctPresets() {
    static const std::vector<Preset> presets{{QT_TR_NOOP("CT brain"), {80.0, 40.0}},
                                             {QT_TR_NOOP("CT bone"), {2000.0, 500.0}},
                                             {QT_TR_NOOP("CT lung"), {1500.0, -600.0}},
                                             {QT_TR_NOOP("CT abdomen"), {400.0, 40.0}}};
    return presets;
}

void SliceCanvas::applyPreset(std::size_t index) { setWindowLevel(ctPresets().at(index).window); }

void SliceCanvas::applyFullRange() {
    const auto& volume = m_document.loadedVolume().volume;
    if (volume) {
        setWindowLevel(core::defaultWindowLevel(*volume));
    }
}

void SliceCanvas::applyAutomatic() {
    core::SliceDisplay display = m_document.slices().display;
    display.window.reset();
    m_document.setSliceDisplay(display);
}

void SliceCanvas::setThroughTransferFunction(bool through) {
    core::SliceDisplay display = m_document.slices().display;
    display.throughTransferFunction = through;
    m_document.setSliceDisplay(display);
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

glm::dvec2 SliceCanvas::pixelAt(QPointF point) const {
    const QRectF rect = imageRect();
    if (rect.isEmpty()) {
        return glm::dvec2(0.0);
    }
    return {(point.x() - rect.left()) / rect.width() * m_plane.width - 0.5,
            (point.y() - rect.top()) / rect.height() * m_plane.height - 0.5};
}

QPointF SliceCanvas::widgetAt(glm::dvec2 pixel) const {
    const QRectF rect = imageRect();
    return {rect.left() + (pixel.x + 0.5) / m_plane.width * rect.width(),
            rect.top() + (pixel.y + 0.5) / m_plane.height * rect.height()};
}

std::optional<double> SliceCanvas::valueAt(QPointF point) const {
    const QRectF rect = imageRect();
    if (rect.isEmpty() || !rect.contains(point)) {
        return std::nullopt;
    }
    const glm::dvec2 pixel = pixelAt(point);
    const int column = std::clamp(int(std::lround(pixel.x)), 0, m_plane.width - 1);
    const int row = std::clamp(int(std::lround(pixel.y)), 0, m_plane.height - 1);
    const float stored = m_stored[std::size_t(row) * std::size_t(m_plane.width) + column];
    if (std::isnan(stored)) {
        return std::nullopt;
    }
    return m_document.loadedVolume().volume->units().value(stored);
}

QString SliceCanvas::probeText(QPointF point) const {
    const auto& volume = m_document.loadedVolume().volume;
    if (!volume || m_stored.empty() || !imageRect().contains(point)) {
        return {};
    }
    const glm::dvec3 patient = core::patientAtPixel(m_plane, pixelAt(point));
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
    if (!m_ruler) {
        return std::nullopt;
    }
    return glm::distance(core::patientAtPixel(m_plane, m_ruler->first),
                         core::patientAtPixel(m_plane, m_ruler->second));
}

QString SliceCanvas::cornerText() const {
    if (!m_axis || m_stored.empty()) {
        return {};
    }
    const core::WindowLevel window = windowLevel();
    const QString shading = m_document.slices().display.throughTransferFunction
                                ? tr("through the transfer function")
                                : tr("W %1  L %2").arg(number(window.width), number(window.level));
    return tr("%1 %2 of %3, %4 mm\n%5")
        .arg(QString::fromLatin1(core::sliceAxisName(*m_axis)))
        .arg(m_plane.index + 1)
        .arg(m_plane.count)
        .arg(m_plane.position, 0, 'f', 1)
        .arg(shading);
}

void SliceCanvas::moveCrosshairTo(QPointF point) {
    if (!m_stored.empty() && imageRect().contains(point)) {
        m_document.setCrosshair(core::patientAtPixel(m_plane, pixelAt(point)));
    }
}

void SliceCanvas::paintCrosshair(QPainter& painter) const {
    const auto& crosshair = m_document.slices().crosshair;
    if (!crosshair) {
        return;
    }
    const QRectF rect = imageRect();
    const QPointF at = widgetAt(core::pixelAtPatient(m_plane, *crosshair));
    // Each line is where another plane meets this one, in that plane's colour: the vertical
    // line's plane faces across, the horizontal one's faces down.
    painter.setPen(QPen(sliceColour(m_plane.column), 1.0));
    painter.drawLine(QPointF(at.x(), rect.top()), QPointF(at.x(), at.y() - kCrosshairGap));
    painter.drawLine(QPointF(at.x(), at.y() + kCrosshairGap), QPointF(at.x(), rect.bottom()));
    painter.setPen(QPen(sliceColour(m_plane.row), 1.0));
    painter.drawLine(QPointF(rect.left(), at.y()), QPointF(at.x() - kCrosshairGap, at.y()));
    painter.drawLine(QPointF(at.x() + kCrosshairGap, at.y()), QPointF(rect.right(), at.y()));
}

void SliceCanvas::paintRuler(QPainter& painter) const {
    if (!m_ruler) {
        return;
    }
    const QPointF from = widgetAt(m_ruler->first), to = widgetAt(m_ruler->second);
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
    painter.fillRect(QRectF(0, 0, width(), 3), sliceColour(m_plane.normal));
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

bool SliceCanvas::event(QEvent* event) {
    if (event->type() == QEvent::ShortcutOverride) {
        // The preset keys are this view's while it has focus (see kPresetKeys).
        const auto* key = static_cast<QKeyEvent*>(event);
        const bool preset =
            key->key() == Qt::Key_0 ||
            std::find(kPresetKeys.begin(), kPresetKeys.end(), key->key()) != kPresetKeys.end();
        if (preset && key->modifiers() == Qt::NoModifier) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void SliceCanvas::keyPressEvent(QKeyEvent* event) {
    const auto preset = std::find(kPresetKeys.begin(), kPresetKeys.end(), event->key());
    if (event->key() == Qt::Key_PageUp || event->key() == Qt::Key_Up) {
        step(1);
    } else if (event->key() == Qt::Key_PageDown || event->key() == Qt::Key_Down) {
        step(-1);
    } else if (preset != kPresetKeys.end() && event->modifiers() == Qt::NoModifier) {
        applyPreset(std::size_t(preset - kPresetKeys.begin()));
    } else if (event->key() == Qt::Key_0 && event->modifiers() == Qt::NoModifier) {
        applyFullRange();
    } else if (event->key() == Qt::Key_Escape && m_ruler) {
        m_ruler.reset();
        update();
    } else {
        QWidget::keyPressEvent(event);
    }
}

void SliceCanvas::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        return;
    }
    m_pressAt = event->position();
    m_moved = false;
    if (event->modifiers() & Qt::ShiftModifier) {
        m_drag = Drag::Crosshair;  // 3D Slicer's habit
        moveCrosshairTo(m_pressAt);
    } else if (event->modifiers() & Qt::ControlModifier) {
        m_drag = Drag::Ruler;
        const glm::dvec2 at = pixelAt(m_pressAt);
        m_ruler = std::pair(at, at);
        update();
    } else {
        m_drag = Drag::Window;
        m_dragStart = windowLevel();
        m_dragKey = MergeKey::sliceWindowDrag();
    }
}

void SliceCanvas::mouseMoveEvent(QMouseEvent* event) {
    emit probed(probeText(event->position()));
    if (!(event->buttons() & Qt::LeftButton) || m_drag == Drag::None) {
        return;
    }
    const QPointF travel = event->position() - m_pressAt;
    m_moved = m_moved || travel.manhattanLength() >= QApplication::startDragDistance();
    if (m_drag == Drag::Crosshair) {
        moveCrosshairTo(event->position());
    } else if (m_drag == Drag::Ruler) {
        m_ruler->second = pixelAt(event->position());
        update();
    } else if (m_moved) {
        // A full drag across the view spans the volume's whole range, as in Slicer.
        const auto& volume = m_document.loadedVolume().volume;
        const double range = volume ? core::defaultWindowLevel(*volume).width : 1.0;
        setWindowLevel({m_dragStart.width + travel.x() / std::max(width(), 1) * range,
                        m_dragStart.level - travel.y() / std::max(height(), 1) * range},
                       m_dragKey);
    }
}

void SliceCanvas::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        return;
    }
    if (m_drag == Drag::Window && !m_moved) {
        moveCrosshairTo(event->position());  // a click, not a drag
    }
    if (m_drag == Drag::Ruler && !m_moved) {
        // A Ctrl + click, not a measurement: a peak at the value there, and no ruler of length 0.
        m_ruler.reset();
        update();
        if (const std::optional<double> value = valueAt(event->position())) {
            emit peakRequested(*value);
        }
    }
    m_drag = Drag::None;
}

void SliceCanvas::leaveEvent(QEvent* event) {
    emit probed({});
    QWidget::leaveEvent(event);
}

void SliceCanvas::contextMenuEvent(QContextMenuEvent* event) {
    if (m_stored.empty()) {
        return;
    }
    QMenu menu(this);
    const auto& presets = ctPresets();
    for (std::size_t i = 0; i < presets.size(); ++i) {
        QAction* action = menu.addAction(tr("%1 (W %2, L %3)")
                                             .arg(tr(presets[i].name))
                                             .arg(presets[i].window.width)
                                             .arg(presets[i].window.level),
                                         this, [this, i] { applyPreset(i); });
        action->setShortcut(kPresetKeys[i]);
    }
    menu.addAction(tr("Full range"), this, &SliceCanvas::applyFullRange)->setShortcut(Qt::Key_0);
    menu.addAction(tr("Automatic (the histogram's %1 to %2 %)")
                       .arg(100.0 * core::kRobustLowFraction)
                       .arg(100.0 * core::kRobustHighFraction),
                   this, &SliceCanvas::applyAutomatic);
    menu.addSeparator();
    QAction* through = menu.addAction(tr("Show through the transfer function"));
    through->setCheckable(true);
    through->setChecked(m_document.slices().display.throughTransferFunction);
    connect(through, &QAction::toggled, this, &SliceCanvas::setThroughTransferFunction);
    menu.exec(event->globalPos());
}

}  // namespace voxscope::ui
