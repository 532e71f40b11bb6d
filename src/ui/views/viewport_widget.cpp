#include "ui/views/viewport_widget.h"

#include "ui/views/legend_overlay.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalBlocker>
#include <QWheelEvent>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "core/scene/picking.h"
#include "ui/document/scene_document.h"
#include "ui/views/orientation_overlay.h"
#include "ui/views/slice_canvas.h"
#include "ui/views/slice_colours.h"
#include "ui/views/slice_planes_overlay.h"
#include "ui/views/view_surface.h"

namespace voxscope::ui {

namespace {

// Degrees the perspective camera turns per pixel of a right drag.
constexpr float kOrbitDegreesPerPixel = 0.4f;
// Zoom factor per wheel notch (120 units of angleDelta).
constexpr float kZoomPerNotch = 1.15f;
// An interaction counts as paused after this long without a step.
constexpr int kSettleMs = 200;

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

// The point on the arcball (a unit sphere over the viewport centred on `centre`, `radius`
// pixels) under a widget position, in view space (x right, y up, z towards the eye).
glm::vec3 arcballPoint(QPointF position, QPointF centre, float radius) {
    glm::vec3 p{float(position.x() - centre.x()) / radius,
                float(centre.y() - position.y()) / radius, 0.0f};
    const float lengthSquared = p.x * p.x + p.y * p.y;
    if (lengthSquared <= 1.0f) {
        p.z = std::sqrt(1.0f - lengthSquared);
    } else {
        p /= std::sqrt(lengthSquared);
    }
    return p;
}

}  // namespace

ViewportWidget::ViewportWidget(SceneDocument& document, ViewSurface* surface, core::ViewKind kind,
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
    // Changes coalesce: one frame for everything that changed before the event loop runs on.
    m_frameWanted.setSingleShot(true);
    m_frameWanted.setInterval(0);
    connect(&m_frameWanted, &QTimer::timeout, this, &ViewportWidget::drawFrame);
    m_frameWanted.start();
    // Through the event loop, so that a click or a key waiting there stops refinement first.
    m_refine.setSingleShot(true);
    m_refine.setInterval(0);
    connect(&m_refine, &QTimer::timeout, this, &ViewportWidget::refine);
    m_overlay = new OrientationOverlay(this);  // over the canvas, under the title
    if (kind == core::ViewKind::Perspective) {
        m_legend = new LegendOverlay(m_document, this);  // the 3D view's, when shown
    }
    m_cutOverlay = new CutOverlay(this);
    if (kind != core::ViewKind::Perspective) {
        // Over the scene and its overlays, under the title and the selector.
        m_sliceCanvas = new SliceCanvas(m_document, std::size_t(kind) - 1, this);
        connect(m_sliceCanvas, &SliceCanvas::peakRequested, this,
                &ViewportWidget::slicePeakRequested);
    } else {
        m_slicePlanes = new SlicePlanesOverlay(this);
        for (const auto changed : {&SceneDocument::sliceViewsChanged, &SceneDocument::volumeChanged,
                                   &SceneDocument::sceneChanged}) {
            connect(&m_document, changed, this, &ViewportWidget::updateSlicePlanes);
        }
    }
    m_label = new QLabel(title(), this);
    m_label->setStyleSheet("color: #d0d0d0; background: transparent; padding: 4px;");
    m_label->setAttribute(Qt::WA_TransparentForMouseEvents);
    if (m_sliceCanvas) {
        m_sliceSelector = new QComboBox(this);
        m_sliceSelector->setObjectName("sliceSelector");
        m_sliceSelector->setToolTip(
            tr("What this view shows: the scene, or a slice of the volume"));
        m_sliceSelector->addItem(tr("Scene"));
        for (const char* name :
             {QT_TR_NOOP("Axial"), QT_TR_NOOP("Coronal"), QT_TR_NOOP("Sagittal"),
              QT_TR_NOOP("i plane"), QT_TR_NOOP("j plane"), QT_TR_NOOP("k plane")}) {
            m_sliceSelector->addItem(tr(name));
        }
        // Item 1 + n is SliceAxis n. A new plane shows the slice through the crosshair, or
        // the middle one.
        connect(m_sliceSelector, &QComboBox::currentIndexChanged, this, [this, kind](int item) {
            core::SliceViewChoice choice;
            const auto& volume = m_document.loadedVolume().volume;
            const auto& crosshair = m_document.slices().crosshair;
            if (item != 0) {
                choice.axis = core::SliceAxis(item - 1);
                if (volume && crosshair) {
                    choice.positionMm =
                        core::slicePlaneThrough(*volume, *choice.axis, *crosshair).position;
                }
            }
            m_document.setSliceView(std::size_t(kind) - 1, choice);
            if (item != 0) {
                m_sliceCanvas->setFocus();
            }
        });
        connect(&m_document, &SceneDocument::sliceViewsChanged, this,
                &ViewportWidget::showSliceChoice);
    }
    setMinimumSize(120, 90);
    setFocusPolicy(Qt::StrongFocus);
    m_settle.setSingleShot(true);
    m_settle.setInterval(kSettleMs);
    connect(&m_settle, &QTimer::timeout, this, [this] {
        m_interacting = false;
        redraw();  // the full-quality frame
    });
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
    connect(&m_document, &SceneDocument::volumeChanged, this, &ViewportWidget::redraw);
    // A click's new outline shows at once at reduced resolution where full frames are slow
    // (pancreas16 on llvmpipe: the selection came 1.5-2 s after the click).
    connect(&m_document, &SceneDocument::selectionChanged, this, [this] {
        noteInteraction();
        redraw();
    });
}

ViewportWidget::~ViewportWidget() = default;

void ViewportWidget::showSliceChoice() {
    const auto& axis = m_document.slices().views[std::size_t(m_camera.kind) - 1].axis;
    const QSignalBlocker blocker(m_sliceSelector);
    m_sliceSelector->setCurrentIndex(axis ? 1 + int(*axis) : 0);
}

void ViewportWidget::updateSlicePlanes() {
    const auto& volume = m_document.loadedVolume().volume;
    const core::NodeId node = m_document.volumeNode();
    std::vector<SlicePlanesOverlay::Outline> outlines;
    if (volume && node != core::kNoNode) {
        const glm::dmat4 worldFromLocal(m_document.scene().worldMatrix(node));
        for (const core::SliceViewChoice& view : m_document.slices().views) {
            if (!view.axis) {
                continue;
            }
            const core::SlicePlane plane = core::slicePlaneAt(*volume, *view.axis, view.positionMm);
            // The pixels' outer edges, half a pixel beyond the first and last centres.
            const double right = plane.width - 0.5, bottom = plane.height - 0.5;
            const std::array<glm::dvec2, 4> corners{
                {{-0.5, -0.5}, {right, -0.5}, {right, bottom}, {-0.5, bottom}}};
            SlicePlanesOverlay::Outline outline;
            outline.colour = sliceColour(plane.normal);
            for (std::size_t i = 0; i < corners.size(); ++i) {
                const glm::dvec3 voxel =
                    core::voxelAtPatient(*volume, core::patientAtPixel(plane, corners[i]));
                const glm::dvec4 world =
                    worldFromLocal * glm::dvec4(core::localAtVoxel(*volume, voxel), 1.0);
                outline.corners[i] = project(glm::vec3(world));
            }
            outlines.push_back(outline);
        }
    }
    m_slicePlanes->setOutlines(std::move(outlines));
}

bool ViewportWidget::moveCrosshairAlong(const core::Ray& ray) {
    const auto& volume = m_document.loadedVolume().volume;
    const core::NodeId node = m_document.volumeNode();
    const auto hit = m_document.pick(ray);
    if (!volume || !hit || hit->node != node) {
        return false;
    }
    const glm::vec3 world = ray.origin + hit->distance * ray.direction;
    const glm::vec4 local =
        glm::inverse(m_document.scene().worldMatrix(node)) * glm::vec4(world, 1.0f);
    m_document.setCrosshair(
        core::patientAtVoxel(*volume, core::voxelAtLocal(*volume, glm::dvec3(local))));
    return true;
}

void ViewportWidget::setCamera(const core::ViewCamera& camera) {
    m_camera = camera;
    redraw();
}

void ViewportWidget::redraw() { m_frameWanted.start(); }

bool ViewportWidget::framePending() const {
    return m_frameWanted.isActive() || m_surface->framePending();
}

void ViewportWidget::drawFrame() {
    if (!isVisible()) {
        return;  // a hidden view draws when it shows again (showEvent)
    }
    const float scale = frameScale();
    m_framesAveraged = scale == 1.0f ? 1 : 0;
    m_surface->draw(frame(scale));
    const auto& volume = m_document.loadedVolume().volume;
    m_overlay->setView(m_camera, volume && volume->patient());
    updateCutOverlay();
    if (m_slicePlanes) {
        updateSlicePlanes();  // the camera may have moved
    }
}

bool ViewportWidget::refinementWanted() const {
    // Only on top of a full frame of the view as it is now (none is waiting to be drawn), and
    // only where there is a volume to sample: the scene alone comes out the same every time.
    return isVisible() && !m_interacting && !m_frameWanted.isActive() &&
           !m_surface->framePending() && m_framesAveraged >= 1 &&
           m_framesAveraged < m_refineFrames &&
           double(m_framesAveraged) * m_fullFrameMs < kRefineBudgetMs &&
           m_document.viewFrame().drawsVolume();
}

void ViewportWidget::refine() {
    if (!refinementWanted()) {
        return;
    }
    core::ViewFrame next = frame(1.0f);
    next.framesBefore = m_framesAveraged;
    next.settings.jitter = true;
    next.settings.jitterFrame = m_framesAveraged;
    ++m_framesAveraged;
    m_surface->draw(std::move(next));
}

void ViewportWidget::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    redraw();  // what changed while it was hidden (F4 back to four views)
}

QImage ViewportWidget::grabFramebuffer() {
    const float scale = frameScale();
    m_framesAveraged = scale == 1.0f ? 1 : 0;  // the picture starts again from this frame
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
    frame.bandMs = scale == 1.0f && m_fullFrameMs > kBandedAboveMs ? kBandMs : 0.0;
    frame.background = kBackground;
    return frame;
}

QString ViewportWidget::title() const {
    const QString name = viewTitle(m_camera.kind);
    // Why a surface draws as it does is in the status bar (MainWindow): four copies of it
    // would hide the pictures.
    const QString drawnWith = m_surface->drawnWith();
    return drawnWith.isEmpty() ? name : tr("%1 (%2)").arg(name, drawnWith);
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
    if (m_drawError.isEmpty()) {
        m_label->setText(message.isEmpty() ? title() : message);
        m_label->adjustSize();
    }
}

void ViewportWidget::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    m_surface->setGeometry(rect());
    m_overlay->setGeometry(rect());
    if (m_legend) {
        m_legend->setGeometry(rect());
    }
    m_cutOverlay->setGeometry(rect());
    if (m_slicePlanes) {
        m_slicePlanes->setGeometry(rect());
    }
    if (m_sliceCanvas) {
        m_sliceCanvas->setGeometry(rect());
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

float ViewportWidget::frameScale() const {
    if (!m_interacting || m_fullFrameMs <= m_smoothFrameMs) {
        return 1.0f;
    }
    // The ray marcher's time goes with the pixel count: scale each side by the square root.
    return std::max(kMinInteractiveScale, float(std::sqrt(m_smoothFrameMs / m_fullFrameMs)));
}

void ViewportWidget::frameDrawn(float scale, double milliseconds) {
    m_lastScale = scale;
    if (m_peakClock.isValid()) {
        // The click's picture: its one TF upload and the frame with it (issue 19's figure).
        m_lastPeakMs = double(m_peakClock.nsecsElapsed()) / 1e6;
        m_peakClock.invalidate();
        std::fprintf(stderr,
                     "voxscope: peak added: %.1f ms from the click to the new picture (%dx%d "
                     "pixels at scale %.2f)\n",
                     *m_lastPeakMs, width(), height(), double(scale));
    }
    if (scale == 1.0f) {
        m_fullFrameMs = milliseconds;
    }
    emit frameTimed(milliseconds);
    if (refinementWanted()) {
        m_refine.start();
    }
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

void ViewportWidget::noteInteraction() {
    m_interacting = true;
    m_settle.start();
}

std::optional<glm::vec3> ViewportWidget::onViewPlane(QPointF position, glm::vec3 point) const {
    const core::Ray ray = rayAt(position);
    const glm::vec3 normal = glm::normalize(m_camera.orbit.target - m_camera.eye());
    const float facing = glm::dot(ray.direction, normal);
    if (std::abs(facing) < 1e-6f) {
        return std::nullopt;
    }
    const float t = glm::dot(point - ray.origin, normal) / facing;
    return ray.origin + t * ray.direction;
}

void ViewportWidget::beginNodeDrag(core::NodeId id, QPointF position) {
    const core::Scene& scene = m_document.scene();
    const core::SceneNode& node = scene.node(id);
    NodeDrag drag;
    drag.node = id;
    drag.start = node.transform;
    drag.parentWorld =
        node.parent == core::kNoNode ? glm::mat4(1.0f) : scene.worldMatrix(node.parent);
    drag.pivotWorld = glm::vec3(scene.worldMatrix(id) * glm::vec4(0, 0, 0, 1));
    drag.grabWorld = onViewPlane(position, drag.pivotWorld).value_or(drag.pivotWorld);
    drag.pressPosition = position;
    drag.mergeKey = MergeKey::nodeDrag(id);
    m_nodeDrag = drag;
}

void ViewportWidget::dragTranslate(QPointF position) {
    const NodeDrag& drag = *m_nodeDrag;
    const auto now = onViewPlane(position, drag.pivotWorld);
    if (!now) {
        return;
    }
    const glm::vec3 deltaWorld = *now - drag.grabWorld;
    core::Transform moved = drag.start;
    moved.translation += glm::inverse(glm::mat3(drag.parentWorld)) * deltaWorld;
    m_document.setTransform(drag.node, moved, drag.mergeKey);
}

void ViewportWidget::dragRotate(QPointF position) {
    const NodeDrag& drag = *m_nodeDrag;
    const QPointF centre = project(drag.pivotWorld);
    const float radius = 0.45f * float(std::min(width(), height()));
    const glm::vec3 from = arcballPoint(drag.pressPosition, centre, radius);
    const glm::vec3 to = arcballPoint(position, centre, radius);
    const glm::vec3 axisView = glm::cross(from, to);
    if (glm::length(axisView) < 1e-6f) {
        return;
    }
    const float angle = std::acos(std::clamp(glm::dot(from, to), -1.0f, 1.0f));
    const glm::mat3 worldFromView = glm::inverse(glm::mat3(m_camera.viewMatrix()));
    const glm::quat turnWorld = glm::angleAxis(angle, glm::normalize(worldFromView * axisView));
    // The turn is about the world axis; in the parent's frame that is R^-1 turn R.
    const glm::quat parentRotation = core::decompose(drag.parentWorld).rotation;
    core::Transform turned = drag.start;
    turned.rotation = glm::normalize(glm::inverse(parentRotation) * turnWorld * parentRotation *
                                     drag.start.rotation);
    m_document.setTransform(drag.node, turned, drag.mergeKey);
}

void ViewportWidget::setTool(Tool tool) {
    m_tool = tool;
    m_cutDrag.reset();
    updateCutOverlay();
}

std::optional<CutOverlay::Shape> ViewportWidget::cutShape(std::array<QPointF, 7>* axes) const {
    const core::NodeId node = m_document.volumeNode();
    const auto& volume = m_document.loadedVolume().volume;
    if (m_tool != Tool::Crop || node == core::kNoNode || !volume) {
        return std::nullopt;
    }
    const glm::mat4 worldFromLocal = m_document.scene().worldMatrix(node);
    const auto at = [&](glm::vec3 local) {
        return project(glm::vec3(worldFromLocal * glm::vec4(local, 1.0f)));
    };
    // Pixels per unit of a value along a local direction, measured over a tenth of a unit
    // (short enough that perspective keeps it straight).
    const auto axisAt = [&](glm::vec3 local, glm::vec3 perUnit) {
        return (at(local + 0.1f * perUnit) - at(local)) / 0.1;
    };
    constexpr double kMinAxisPixels = 20.0;  // a face seen edge on: no handle
    const core::RenderSettings& settings = m_document.renderSettings();
    const glm::vec3 extent = volume->normalizedExtent();
    const core::LocalBox box = core::croppedBox(extent, settings.crop);
    CutOverlay::Shape shape;
    for (int corner = 0; corner < 8; ++corner) {
        shape.corners[std::size_t(corner)] =
            at({corner & 1 ? box.high.x : box.low.x, corner & 2 ? box.high.y : box.low.y,
                corner & 4 ? box.high.z : box.low.z});
    }
    for (int face = 0; face < core::kCropFaces; ++face) {
        glm::vec3 perUnit(0.0f);
        perUnit[face / 2] = extent[face / 2];
        const glm::vec3 centre = core::cropFaceCentre(extent, settings.crop, face);
        const QPointF axis = axisAt(centre, perUnit);
        if (std::hypot(axis.x(), axis.y()) >= kMinAxisPixels) {
            shape.faces[std::size_t(face)] = at(centre);
        }
        if (axes) {
            (*axes)[std::size_t(face)] = axis;
        }
    }
    if (settings.clip.enabled) {
        const glm::vec3 anchor = core::clipPlaneAnchor(settings.clip);
        const glm::vec3 perUnit =
            settings.clip.normal / glm::dot(settings.clip.normal, settings.clip.normal);
        shape.clipAnchor = at(anchor);
        shape.clipNormalEnd = at(anchor + 0.15f * glm::normalize(settings.clip.normal));
        if (axes) {
            (*axes)[CutOverlay::kClipHandle] = axisAt(anchor, perUnit);
        }
    }
    shape.active = m_cutDrag ? m_cutDrag->handle : -1;
    return shape;
}

void ViewportWidget::updateCutOverlay() { m_cutOverlay->setShape(cutShape()); }

bool ViewportWidget::beginCutDrag(QPointF position) {
    std::array<QPointF, 7> axes;
    const auto shape = cutShape(&axes);
    m_cutOverlay->setShape(shape);
    const int handle = m_cutOverlay->handleAt(position);
    if (handle < 0) {
        return false;
    }
    const core::RenderSettings& settings = m_document.renderSettings();
    const float start =
        handle == CutOverlay::kClipHandle
            ? settings.clip.distance
            : (handle % 2 == 0 ? settings.crop.low : settings.crop.high)[handle / 2];
    m_cutDrag =
        CutDrag{handle, start, position, axes[std::size_t(handle)], MergeKey::renderSettingDrag()};
    updateCutOverlay();
    return true;
}

void ViewportWidget::dragCut(QPointF position) {
    const QPointF travel = position - m_cutDrag->pressPosition;
    const QPointF axis = m_cutDrag->axis;
    const double lengthSquared = QPointF::dotProduct(axis, axis);
    if (lengthSquared <= 0.0) {
        return;
    }
    const float value = m_cutDrag->start + float(QPointF::dotProduct(travel, axis) / lengthSquared);
    core::RenderSettings settings = m_document.renderSettings();
    if (m_cutDrag->handle == CutOverlay::kClipHandle) {
        settings.clip.distance = value;
    } else {
        settings.crop = core::movedCropFace(settings.crop, m_cutDrag->handle, value);
    }
    m_document.setRenderSettings(settings, m_cutDrag->mergeKey);
}

void ViewportWidget::setLegendVisible(bool visible) {
    if (m_legend) {
        m_legend->setVisible(visible);
    }
}

bool ViewportWidget::legendVisible() const { return m_legend && m_legend->isVisible(); }

bool ViewportWidget::showsSlice() const { return m_sliceCanvas && m_sliceCanvas->axis(); }

bool ViewportWidget::requestPeakAt(QPointF point) {
    QElapsedTimer clock;
    clock.start();
    const std::optional<double> value = m_document.valueShownAlong(rayAt(point));
    if (!value) {
        return false;
    }
    const quint64 versionBefore = m_document.transferVersion();
    emit peakRequested(*value);
    // A peak that changes nothing (the same colour and opacity already there) draws no frame:
    // then there is nothing to time.
    if (m_document.transferVersion() != versionBefore) {
        m_peakClock = clock;
    }
    return true;
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier) &&
        requestPeakAt(event->position())) {
        return;
    }
    if (event->button() == Qt::LeftButton && m_tool == Tool::Crop &&
        beginCutDrag(event->position())) {
        return;
    }
    if (event->button() == Qt::LeftButton && m_slicePlanes && m_document.showsSlices() &&
        (event->modifiers() & Qt::ShiftModifier) && moveCrosshairAlong(rayAt(event->position()))) {
        return;
    }
    if (event->button() == Qt::LeftButton) {
        const auto hit = m_document.pick(rayAt(event->position()));
        m_document.select(hit ? hit->node : core::kNoNode);
        if (hit && (m_tool == Tool::Translate || m_tool == Tool::Rotate)) {
            beginNodeDrag(hit->node, event->position());
        }
    } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        m_cameraDragFrom = event->position();
        m_cameraButton = event->button();
    }
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    if (event->buttons() != Qt::NoButton) {
        noteInteraction();
    }
    if (m_cutDrag && (event->buttons() & Qt::LeftButton)) {
        dragCut(event->position());
        return;
    }
    if (m_nodeDrag && (event->buttons() & Qt::LeftButton)) {
        if (m_tool == Tool::Translate) {
            dragTranslate(event->position());
        } else if (m_tool == Tool::Rotate) {
            dragRotate(event->position());
        }
        return;
    }
    if (!m_cameraDragFrom) {
        return;
    }
    const QPointF delta = event->position() - *m_cameraDragFrom;
    m_cameraDragFrom = event->position();
    const bool pan = m_cameraButton == Qt::MiddleButton ||
                     (event->modifiers() & Qt::ShiftModifier) ||
                     m_camera.kind != core::ViewKind::Perspective;
    if (pan) {
        m_camera.panByPixels({float(delta.x()), float(delta.y())}, float(height()));
    } else {
        m_camera.orbitBy(-kOrbitDegreesPerPixel * float(delta.x()),
                         kOrbitDegreesPerPixel * float(delta.y()));
    }
    emit cameraChanged();
    redraw();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_nodeDrag.reset();
        if (m_cutDrag) {
            m_cutDrag.reset();
            updateCutOverlay();
        }
    } else if (event->button() == m_cameraButton) {
        m_cameraDragFrom.reset();
        m_cameraButton = Qt::NoButton;
    }
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    const float notches = float(event->angleDelta().y()) / 120.0f;
    noteInteraction();
    m_camera.zoomBy(std::pow(kZoomPerNotch, notches));
    emit cameraChanged();
    redraw();
}

}  // namespace voxscope::ui
