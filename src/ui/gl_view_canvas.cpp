#include "ui/gl_view_canvas.h"

#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QSurfaceFormat>

#include "core/base/input_error.h"
#include "render/frame.h"
#include "render/scene_frame.h"
#include "render/scene_renderer.h"
#include "render/volume_renderer.h"
#include "ui/gpu_share.h"
#include "ui/scene_document.h"
#include "ui/viewport_widget.h"

namespace voxscope::ui {

GlViewCanvas::GlViewCanvas(ViewportWidget& view, GpuShare& gpuShare)
    : QOpenGLWidget(&view), m_view(view), m_gpuShare(gpuShare) {
    setAttribute(Qt::WA_TransparentForMouseEvents);  // the view handles its own input
    setFocusPolicy(Qt::NoFocus);
}

GlViewCanvas::~GlViewCanvas() {
    releaseGl();
    // QOpenGLWidget's destructor, which runs after this one, destroys the context: its
    // aboutToBeDestroyed must not call releaseGl on what is by then no longer a GlViewCanvas
    // (UBSan's vptr check caught that).
    if (QOpenGLContext* current = context()) {
        disconnect(current, nullptr, this, nullptr);
    }
}

void GlViewCanvas::releaseGl() {
    if (m_renderer && context()) {
        makeCurrent();
        m_renderer.reset();
        m_volumeRenderer.reset();  // the last viewport to let go deletes the shared textures
        m_frame.reset();
        doneCurrent();
    }
}

void GlViewCanvas::initializeGL() {
    // QOpenGLWidget may replace its context (re-parenting a widget does): free our objects in
    // the old one while it is still current.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &GlViewCanvas::releaseGl,
            Qt::UniqueConnection);
    // The window checked for OpenGL 3.3 before it made this canvas (ui/opengl_support.h); a
    // context that still comes out older, or shaders that do not compile, leave the view
    // blank with the reason in its corner, and the rest of the application works on
    // (nothing may throw out of a Qt event handler).
    const QSurfaceFormat format = context()->format();
    if (!context()->isValid() || format.version() < qMakePair(3, 3)) {
        m_view.showDrawError(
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
        m_view.showDrawError(QString::fromStdString(e.what()));
    }
}

void GlViewCanvas::paintGL() {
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
    const float scale = m_view.frameScale();
    m_frame->resize(std::max(1, int(fullWidth * scale)), std::max(1, int(fullHeight * scale)));
    m_frame->bindForScene();
    render::clearFrame(ViewportWidget::kBackground);
    const core::ViewCamera& camera = m_view.camera();
    const SceneDocument& document = m_view.document();
    m_renderer->draw(document.scene(), camera.viewMatrix(),
                     camera.projectionMatrix(m_view.aspect()),
                     camera.kind != core::ViewKind::Perspective, document.selected());
    drawVolume();
    m_frame->copyTo(defaultFramebufferObject(), fullWidth, fullHeight);
    render::waitForGpu();  // so the time below is the frame's, not only the CPU's share of it
    m_view.frameDrawn(scale, double(timer.nsecsElapsed()) / 1e6);
}

void GlViewCanvas::drawVolume() {
    // First, with or without a volume to draw: a volume closed since the last frame lets go of
    // its GPU copy here.
    const SceneDocument& document = m_view.document();
    const QString error = m_gpuShare.update(document);
    const core::NodeId node = document.volumeNode();
    const bool hasVolume = node != core::kNoNode && document.loadedVolume().volume;
    m_view.showVolumeMessage(hasVolume ? error : QString());
    if (!hasVolume || !error.isEmpty()) {
        return;
    }
    m_frame->bindForVolume();
    render::VolumeView view;
    const core::ViewCamera& camera = m_view.camera();
    view.view = camera.viewMatrix();
    view.projection = camera.projectionMatrix(m_view.aspect());
    view.worldFromLocal = document.scene().worldMatrix(node);
    view.viewport = {0, 0, m_frame->width(), m_frame->height()};
    view.sceneDepthTexture = m_frame->depthTexture();
    try {
        m_volumeRenderer->draw(view, document.renderSettings());
    } catch (const core::InputError& e) {
        m_view.showVolumeMessage(QString::fromStdString(e.what()));  // the scene still draws
    }
}

}  // namespace voxscope::ui
