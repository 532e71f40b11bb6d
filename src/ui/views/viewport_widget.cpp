#include "ui/views/viewport_widget.h"

#include <QComboBox>
#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>
#include <cstdio>
#include <glm/matrix.hpp>

#include "ui/document/scene_document.h"
#include "ui/views/cut_overlay.h"
#include "ui/views/interaction/cut_handles.h"
#include "ui/views/interaction/interactions.h"
#include "ui/views/interaction/slice_commands.h"
#include "ui/views/legend_overlay.h"
#include "ui/views/orientation_overlay.h"
#include "ui/views/slice_canvas.h"
#include "ui/views/slice_planes_overlay.h"
#include "ui/views/slice_view.h"
#include "ui/views/view_surface.h"

namespace voxscope::ui {

namespace {

QString viewTitle(core::ViewKind kind) {
    switch (kind) {
        case core::ViewKind::Perspective:
            return QObject::tr("Perspective");
        case core::ViewKind::Top:
            return QObject::tr("Top");
        case core::ViewKind::Front:
            return QObject::tr("Front");
        case core::ViewKind::Side:
            return QObject::tr("Side");
    }
    return {};
}

}  // namespace

ViewportWidget::ViewportWidget(SceneDocument& document, SceneSurface* surface, core::ViewKind kind,
                               QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_camera(core::ViewCamera::standard(kind)),
      m_surface(surface),
      m_label(nullptr) {
    m_surface->setParent(this);
    connect(m_surface, &ViewSurface::frameDrawn, this, &ViewportWidget::frameDrawn);
    connect(m_surface, &ViewSurface::drawFailed, this, &ViewportWidget::showDrawError);
    connect(m_surface, &ViewSurface::volumeMessage, this, &ViewportWidget::showVolumeMessage);
    m_clock.start();
    // Through the event loop, so that a click or a key waiting there comes first; changes
    // before it runs make one frame.
    m_paceTimer.setSingleShot(true);
    connect(&m_paceTimer, &QTimer::timeout, this, &ViewportWidget::pace);
    m_overlay = new OrientationOverlay(this);  // over the canvas, under the title
    if (kind == core::ViewKind::Perspective) {
        m_legend = new LegendOverlay(m_document, this);  // the 3D view's, when shown
    }
    m_cutOverlay = new CutOverlay(this);
    if (kind == core::ViewKind::Perspective) {
        m_slicePlanes = new SlicePlanesOverlay(this);
        for (const auto changed : {&SceneDocument::sliceViewsChanged, &SceneDocument::volumeChanged,
                                   &SceneDocument::sceneChanged}) {
            connect(&m_document, changed, this, &ViewportWidget::updateSlicePlanes);
        }
    }
    m_label = new QLabel(title(), this);
    m_label->setStyleSheet("color: #d0d0d0; background: transparent; padding: 4px;");
    m_label->setAttribute(Qt::WA_TransparentForMouseEvents);
    if (kind != core::ViewKind::Perspective) {
        m_slice = new SliceView(m_document, std::size_t(kind) - 1, this);
        connect(m_slice, &SliceView::planeChosen, this, [this] { setFocus(); });
        m_sliceCanvas = m_slice->canvas();
        m_sliceSelector = m_slice->selector();
        m_label->raise();  // the slice covers the scene and its overlays, not the title
        m_sliceSelector->raise();
    }
    addInteractions(kind);
    setMinimumSize(120, 90);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // the slice's probe follows the cursor
    connectDocument();
    schedule();
}

ViewportWidget::~ViewportWidget() = default;

void ViewportWidget::addInteractions(core::ViewKind kind) {
    m_sceneInteractions.add(makePeakPick());
    m_cutHandles = m_sceneInteractions.add(std::make_unique<CutHandles>());
    if (kind == core::ViewKind::Perspective) {
        m_sceneInteractions.add(makeCrosshairPick());
    }
    m_sceneInteractions.add(makeNodeManipulator());
    m_sceneInteractions.add(makeCameraNavigation());
    if (m_sliceCanvas) {
        m_sliceInteractions.add(makeSliceCrosshairDrag());
        m_sliceInteractions.add(makeSliceRuler());
        m_sliceInteractions.add(makeSliceWindowing());
        m_sliceInteractions.add(makeSliceStepping());
    }
}

void ViewportWidget::connectDocument() {
    connect(&m_document, &SceneDocument::sceneChanged, this, [this] {
        noteInteraction();  // a node dragged in another view arrives as a stream of changes
        redraw();
    });
    // A transfer-function stroke or a settings spin box also arrives as a stream of changes.
    for (const auto changed :
         {&SceneDocument::transferFunctionChanged, &SceneDocument::renderSettingsChanged}) {
        connect(&m_document, changed, this, [this] {
            noteInteraction();
            redraw();
            updateCutOverlay();  // at once: a slow frame must not hold back the handles
        });
    }
    connect(&m_document, &SceneDocument::renderSettingsChanged, this, [this] {
        showVolumeMessage(m_volumeMessage);  // the title's hint follows the mode and the cut
    });
    connect(&m_document, &SceneDocument::volumeChanged, this, &ViewportWidget::redraw);
    // A click's new outline shows at once at reduced resolution where full frames are slow
    // (pancreas16 on llvmpipe: the selection came 1.5-2 s after the click).
    connect(&m_document, &SceneDocument::selectionChanged, this, [this] {
        noteInteraction();
        redraw();
    });
}

void ViewportWidget::setSliceRuler(std::optional<std::pair<glm::dvec2, glm::dvec2>> ruler) {
    m_slice->setRuler(ruler);
}

void ViewportWidget::updateSlicePlanes() {
    m_slicePlanes->showPlanes(m_document, [this](glm::vec3 world) { return project(world); });
}

void ViewportWidget::setCamera(const core::ViewCamera& camera) {
    m_camera = camera;
    redraw();
}

void ViewportWidget::cameraMoved() {
    emit cameraChanged();
    redraw();
}

void ViewportWidget::redraw() {
    m_pacer.request();
    schedule();
}

void ViewportWidget::noteInteraction() {
    m_pacer.interact(nowMs());
    schedule();
}

bool ViewportWidget::framePending() const { return m_pacer.wanted() || m_surface->framePending(); }

bool ViewportWidget::canRefine() const {
    return m_pacer.refinementWanted(true) && isVisible() && !m_surface->framePending() &&
           m_document.viewFrame().drawsVolume();
}

void ViewportWidget::schedule() {
    const double now = nowMs();
    const std::optional<double> wakeAt = m_pacer.wakeAt(now, canRefine());
    if (!wakeAt) {
        m_paceTimer.stop();
        return;
    }
    m_paceTimer.start(std::max(0, int(std::ceil(*wakeAt - now))));
}

void ViewportWidget::pace() {
    const std::optional<core::FramePacer::Frame> next = m_pacer.next(nowMs(), canRefine());
    if (next && !isVisible()) {
        m_pacer.notDrawn();  // a hidden view draws when it shows again (showEvent)
    } else if (next && next->framesBefore == 0) {
        drawFrame(next->scale);
    } else if (next) {
        drawRefinement(next->framesBefore);
    }
    schedule();
}

void ViewportWidget::drawFrame(float scale) {
    m_surface->draw(frame(scale));
    const auto& volume = m_document.loadedVolume().volume;
    m_overlay->setView(m_camera, volume && volume->patient());
    updateCutOverlay();
    if (m_slicePlanes) {
        updateSlicePlanes();  // the camera may have moved
    }
}

void ViewportWidget::drawRefinement(unsigned framesBefore) {
    core::ViewFrame next = frame(1.0f);
    next.framesBefore = framesBefore;
    next.settings.jitter = true;
    next.settings.jitterFrame = framesBefore;
    m_surface->draw(std::move(next));
}

void ViewportWidget::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    redraw();  // what changed while it was hidden (F4 back to four views)
}

QImage ViewportWidget::grabFramebuffer() {
    const float scale = m_pacer.scale();
    m_pacer.began(scale);  // the picture starts again from this frame
    return m_surface->drawNow(frame(scale));
}

core::ViewFrame ViewportWidget::frame(float scale) const {
    core::ViewFrame frame = m_document.viewFrame();
    frame.view = m_camera.viewMatrix();
    frame.projection = m_camera.projectionMatrix(aspect());
    frame.orthographic = m_camera.kind != core::ViewKind::Perspective;
    const qreal ratio = devicePixelRatioF();
    frame.fullSize = {int(width() * ratio), int(height() * ratio)};
    frame.scale = scale;
    frame.bandMs = scale == 1.0f && m_pacer.fullFrameMs() > kBandedAboveMs ? kBandMs : 0.0;
    frame.background = kBackground;
    return frame;
}

void ViewportWidget::frameDrawn(float scale, double milliseconds) {
    m_pacer.drawn(scale, milliseconds);
    if (m_peakClock.isValid()) {
        // The click's picture: its one TF upload and the frame with it.
        m_lastPeakMs = double(m_peakClock.nsecsElapsed()) / 1e6;
        m_peakClock.invalidate();
        std::fprintf(stderr,
                     "voxscope: peak added: %.1f ms from the click to the new picture (%dx%d "
                     "pixels at scale %.2f)\n",
                     *m_lastPeakMs, width(), height(), double(scale));
    }
    emit frameTimed(milliseconds);
    schedule();  // the next refinement frame, where one is wanted
}

QString ViewportWidget::title() const {
    const QString name = viewTitle(m_camera.kind);
    // Why a surface draws as it does is in the status bar (MainWindow): four copies of it
    // would hide the pictures.
    const QString drawnWith = m_surface->drawnWith();
    const QString named = drawnWith.isEmpty() ? name : tr("%1 (%2)").arg(name, drawnWith);
    const QString hint = projectionHint();
    return hint.isEmpty() ? named : named + "\n" + hint;
}

QString ViewportWidget::projectionHint() const {
    // Around a scan the box holds air, which is every ray's smallest value: an uncut MinIP
    // shows one flat value, a blank picture that looks like a failure.
    const core::RenderSettings& settings = m_document.renderSettings();
    const bool uncut = settings.crop == core::CropBox() && !settings.clip.enabled;
    if (m_camera.kind != core::ViewKind::Perspective || !m_document.loadedVolume().volume ||
        settings.mode != core::RenderMode::MinimumIntensityProjection || !uncut) {
        return {};
    }
    // Short lines: the title sits in a corner of a view a few hundred pixels wide.
    return tr("MinIP sees the air round the scan:\ncrop into the body (Crop, C)");
}

QString ViewportWidget::labelText() const { return m_label->text(); }

void ViewportWidget::showDrawError(const QString& message) {
    m_drawError = message;
    m_label->setText(message);
    m_label->setStyleSheet("color: #ffe0e0; background: #6a2020; padding: 6px;");
    m_label->setWordWrap(true);
    m_label->setMaximumWidth(std::max(200, width()));
    m_label->adjustSize();
}

void ViewportWidget::showVolumeMessage(const QString& message) {
    m_volumeMessage = message;
    if (m_drawError.isEmpty()) {
        m_label->setText(message.isEmpty() ? title() : message);
        m_label->adjustSize();
    }
}

void ViewportWidget::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    for (QWidget* layer : std::initializer_list<QWidget*>{
             m_surface, m_overlay, m_legend, m_cutOverlay, m_slicePlanes, m_sliceCanvas}) {
        if (layer) {
            layer->setGeometry(rect());
        }
    }
    if (m_sliceSelector) {
        m_sliceSelector->adjustSize();
        m_sliceSelector->move(width() - m_sliceSelector->width() - 4, 4);
    }
    redraw();
    if (!m_drawError.isEmpty()) {
        m_label->setMaximumWidth(std::max(200, width()));
    } else if (m_sliceSelector) {
        // The title stops short of the selector ("Top (drawn on the CPU)" ran under it).
        m_label->setMaximumWidth(std::max(40, m_sliceSelector->x() - 4));
    }
    m_label->adjustSize();
}

float ViewportWidget::aspect() const { return float(width()) / float(std::max(height(), 1)); }

glm::mat4 ViewportWidget::worldFromClip() const {
    return glm::inverse(m_camera.projectionMatrix(aspect()) * m_camera.viewMatrix());
}

core::Ray ViewportWidget::rayAt(QPointF point) const {
    return core::rayThroughPoint(worldFromClip(), {float(point.x()), float(point.y())},
                                 {float(width()), float(height())});
}

QPointF ViewportWidget::project(glm::vec3 world) const {
    const glm::vec4 clip =
        m_camera.projectionMatrix(aspect()) * m_camera.viewMatrix() * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0) / 2.0 * width(), (1.0 - ndc.y) / 2.0 * height()};
}

void ViewportWidget::setTool(Tool tool) {
    m_tool = tool;
    m_sceneInteractions.cancel();
    updateCutOverlay();
}

void ViewportWidget::updateCutOverlay() { m_cutHandles->updateOverlay(context()); }

void ViewportWidget::setLegendVisible(bool visible) {
    if (m_legend) {
        m_legend->setVisible(visible);
    }
}

bool ViewportWidget::legendVisible() const { return m_legend && m_legend->isVisible(); }

bool ViewportWidget::showsSlice() const { return m_sliceCanvas && m_sliceCanvas->axis(); }

void ViewportWidget::addPeak(double dataValue, const QElapsedTimer& clock, bool fromSlice) {
    if (fromSlice) {
        emit slicePeakRequested(dataValue);  // the views that show the peak time it (ViewGrid)
        return;
    }
    const quint64 versionBefore = m_document.transferVersion();
    emit peakRequested(dataValue);
    // A peak that changes nothing (the same colour and opacity already there) draws no frame:
    // then there is nothing to time.
    if (m_document.transferVersion() != versionBefore) {
        m_peakClock = clock;
    }
}

InteractionList& ViewportWidget::interactions() {
    if (m_sceneInteractions.inGesture()) {
        return m_sceneInteractions;
    }
    if (m_sliceInteractions.inGesture() || showsSlice()) {
        return m_sliceInteractions;
    }
    return m_sceneInteractions;
}

bool ViewportWidget::takesKey(const QKeyEvent& event) {
    return interactions().takesKey(context(), event);
}

bool ViewportWidget::handleKey(const QKeyEvent& event) {
    return interactions().key(context(), event);
}

bool ViewportWidget::event(QEvent* event) {
    // With the keyboard focus here, a key this view takes is its own, not a shortcut's.
    if (event->type() == QEvent::ShortcutOverride && takesKey(*static_cast<QKeyEvent*>(event))) {
        event->accept();
        return true;
    }
    return QWidget::event(event);
}

void ViewportWidget::keyPressEvent(QKeyEvent* event) {
    if (!handleKey(*event)) {
        QWidget::keyPressEvent(event);
    }
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    interactions().press(context(), *event);
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    if (showsSlice()) {
        probe(m_sliceCanvas->probeText(event->position()));
    } else if (event->buttons() != Qt::NoButton) {
        noteInteraction();
    }
    interactions().move(context(), *event);
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    interactions().release(context(), *event);
}

void ViewportWidget::wheelEvent(QWheelEvent* event) { interactions().wheel(context(), *event); }

void ViewportWidget::leaveEvent(QEvent* event) {
    if (showsSlice()) {
        probe({});
    }
    QWidget::leaveEvent(event);
}

void ViewportWidget::contextMenuEvent(QContextMenuEvent* event) {
    if (!showsSlice() || !m_sliceCanvas->hasSlice()) {
        return;
    }
    QMenu menu(this);
    slice_commands::addMenuEntries(menu, m_document);
    menu.exec(event->globalPos());
}

}  // namespace voxscope::ui
