#include "ui/viewport_widget.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "core/input_error.h"
#include "core/picking.h"
#include "render/frame.h"
#include "render/scene_frame.h"
#include "render/scene_renderer.h"
#include "render/volume_renderer.h"
#include "ui/gpu_share.h"
#include "ui/scene_document.h"

namespace voxscope::ui {

namespace {

// Degrees the perspective camera turns per pixel of a right drag.
constexpr float kOrbitDegreesPerPixel = 0.4f;
// Zoom factor per wheel notch (120 units of angleDelta).
constexpr float kZoomPerNotch = 1.15f;
constexpr glm::vec3 kBackground{0.17f, 0.18f, 0.20f};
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

int nextMergeKey() {
    static int key = 1000;
    return ++key;
}

}  // namespace

ViewportWidget::ViewportWidget(SceneDocument& document, GpuShare& gpuShare, core::ViewKind kind,
                               QWidget* parent)
    : QOpenGLWidget(parent),
      m_document(document),
      m_gpuShare(gpuShare),
      m_camera(core::ViewCamera::standard(kind)),
      m_label(new QLabel(viewTitle(kind), this)) {
    m_label->setStyleSheet("color: #d0d0d0; background: transparent; padding: 4px;");
    m_label->setAttribute(Qt::WA_TransparentForMouseEvents);
    setMinimumSize(120, 90);
    setFocusPolicy(Qt::StrongFocus);
    m_settle.setSingleShot(true);
    m_settle.setInterval(kSettleMs);
    connect(&m_settle, &QTimer::timeout, this, [this] {
        m_interacting = false;
        update();  // the full-quality frame
    });
    connect(&m_document, &SceneDocument::sceneChanged, this, [this] {
        noteInteraction();  // a node dragged in another view arrives as a stream of changes
        update();
    });
    connect(&m_document, &SceneDocument::selectionChanged, this,
            qOverload<>(&ViewportWidget::update));
}

ViewportWidget::~ViewportWidget() {
    releaseGl();
    // QOpenGLWidget's destructor, which runs after this one, destroys the context: its
    // aboutToBeDestroyed must not call releaseGl on what is by then no longer a ViewportWidget
    // (UBSan's vptr check caught that).
    if (QOpenGLContext* current = context()) {
        disconnect(current, nullptr, this, nullptr);
    }
}

void ViewportWidget::setCamera(const core::ViewCamera& camera) {
    m_camera = camera;
    update();
}

void ViewportWidget::releaseGl() {
    if (m_renderer && context()) {
        makeCurrent();
        m_renderer.reset();
        m_volumeRenderer.reset();  // the last viewport to let go deletes the shared textures
        m_frame.reset();
        doneCurrent();
    }
}

void ViewportWidget::initializeGL() {
    // QOpenGLWidget may replace its context (re-parenting a widget does): free our objects in
    // the old one while it is still current.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::releaseGl,
            Qt::UniqueConnection);
    // A context below OpenGL 3.3, or shaders that do not compile, leave the view blank with the
    // reason in its corner; the rest of the application works on (nothing may throw out of a
    // Qt event handler).
    const QSurfaceFormat format = context()->format();
    if (!context()->isValid() || format.version() < qMakePair(3, 3)) {
        showDrawError(
            tr("OpenGL: expected version 3.3 or newer, found %1.%2: this view cannot draw")
                .arg(format.majorVersion())
                .arg(format.minorVersion()));
        return;
    }
    try {
        m_renderer = std::make_unique<render::SceneRenderer>();
        m_volumeRenderer = std::make_unique<render::VolumeRenderer>(m_gpuShare.acquire());
        m_frame = std::make_unique<render::SceneFrame>();
    } catch (const core::InputError& e) {
        m_renderer.reset();
        m_volumeRenderer.reset();
        m_frame.reset();
        showDrawError(QString::fromStdString(e.what()));
    }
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

float ViewportWidget::interactiveScale() const {
    if (m_fullFrameMs <= m_smoothFrameMs) {
        return 1.0f;
    }
    // The ray marcher's time goes with the pixel count: scale each side by the square root.
    return std::max(kMinInteractiveScale, float(std::sqrt(m_smoothFrameMs / m_fullFrameMs)));
}

void ViewportWidget::noteInteraction() {
    m_interacting = true;
    m_settle.start();
}

void ViewportWidget::paintGL() {
    if (!m_renderer) {
        return;
    }
    QElapsedTimer timer;
    timer.start();
    // The opaque scene into our own colour and depth textures, the volume over it reading
    // that depth, then the picture into the widget's framebuffer (scaled up from a reduced
    // resolution while an interaction would otherwise stutter).
    const qreal ratio = devicePixelRatioF();
    const int fullWidth = int(width() * ratio), fullHeight = int(height() * ratio);
    m_lastScale = m_interacting ? interactiveScale() : 1.0f;
    m_frame->resize(std::max(1, int(fullWidth * m_lastScale)),
                    std::max(1, int(fullHeight * m_lastScale)));
    m_frame->bindForScene();
    render::clearFrame(kBackground);
    m_renderer->draw(m_document.scene(), m_camera.viewMatrix(), m_camera.projectionMatrix(aspect()),
                     m_camera.kind != core::ViewKind::Perspective, m_document.selected());
    drawVolume();
    m_frame->copyTo(defaultFramebufferObject(), fullWidth, fullHeight);
    render::waitForGpu();  // so the time below is the frame's, not only the CPU's share of it
    const double milliseconds = double(timer.nsecsElapsed()) / 1e6;
    if (m_lastScale == 1.0f) {
        m_fullFrameMs = milliseconds;
    }
    emit frameTimed(milliseconds);
}

void ViewportWidget::drawVolume() {
    // First, with or without a volume to draw: a volume closed since the last frame lets go of
    // its GPU copy here.
    const QString error = m_gpuShare.update(m_document);
    const core::NodeId node = m_document.volumeNode();
    const bool hasVolume = node != core::kNoNode && m_document.loadedVolume().volume;
    m_label->setText(hasVolume && !error.isEmpty() ? error : viewTitle(m_camera.kind));
    if (!hasVolume || !error.isEmpty()) {
        return;
    }
    m_frame->bindForVolume();
    render::VolumeView view;
    view.view = m_camera.viewMatrix();
    view.projection = m_camera.projectionMatrix(aspect());
    view.worldFromLocal = m_document.scene().worldMatrix(node);
    view.viewport = {0, 0, m_frame->width(), m_frame->height()};
    view.sceneDepthTexture = m_frame->depthTexture();
    try {
        m_volumeRenderer->draw(view, m_document.renderSettings());
    } catch (const core::InputError& e) {
        m_label->setText(QString::fromStdString(e.what()));  // the scene still draws
    }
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
    drag.mergeKey = nextMergeKey();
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

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        const auto hit = core::pick(m_document.scene(), rayAt(event->position()));
        m_document.select(hit ? hit->node : core::kNoNode);
        if (hit && m_tool != Tool::Select) {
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
    update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_nodeDrag.reset();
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
    update();
}

}  // namespace voxscope::ui
