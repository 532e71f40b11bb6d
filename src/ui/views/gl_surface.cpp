#include "ui/views/gl_surface.h"

#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <memory>

#include "core/base/input_error.h"
#include "render/view_renderer.h"
#include "ui/loading/volume_fit.h"

namespace voxscope::ui {

/// The QOpenGLWidget of a GlSurface: draws the surface's newest frame whenever Qt paints it,
/// and reports through the surface's signals.
class GlCanvas final : public QOpenGLWidget {
public:
    GlCanvas(GlSurface& surface, render::SharedVolumeSlot& volumeSlot)
        : QOpenGLWidget(&surface), m_surface(surface), m_volumeSlot(volumeSlot) {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setFocusPolicy(Qt::NoFocus);
    }

    ~GlCanvas() override {
        releaseGl();
        // QOpenGLWidget's destructor, which runs after this one, destroys the context: its
        // aboutToBeDestroyed must not call releaseGl on what is by then no longer a GlCanvas
        // (UBSan's vptr check caught that).
        if (QOpenGLContext* current = context()) {
            disconnect(current, nullptr, this, nullptr);
        }
    }

    void setFrame(core::ViewFrame frame) {
        m_frame = std::move(frame);
        m_frameIsNew = true;
    }
    /// A frame drawn in bands is not yet whole (its next band comes with the next paint).
    bool bandsPending() const { return m_renderer && m_renderer->bandsPending(); }

protected:
    void initializeGL() override {
        // QOpenGLWidget may replace its context (re-parenting a widget does): free our objects
        // in the old one while it is still current.
        connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &GlCanvas::releaseGl,
                Qt::UniqueConnection);
        // The window checked for OpenGL 3.3 before it made this surface
        // (ui/shell/opengl_support.h); a context that still comes out older, or shaders that do not
        // compile, leave the view blank with the reason in its corner, and the rest of the
        // application works on (nothing may throw out of a Qt event handler).
        const QSurfaceFormat format = context()->format();
        if (!context()->isValid() || format.version() < qMakePair(3, 3)) {
            emit m_surface.drawFailed(
                GlSurface::tr("OpenGL: expected version 3.3 or newer, found %1.%2: this view "
                              "cannot draw")
                    .arg(format.majorVersion())
                    .arg(format.minorVersion()));
            return;
        }
        try {
            m_renderer = std::make_unique<render::ViewRenderer>(m_volumeSlot.acquire());
        } catch (const core::InputError& e) {
            emit m_surface.drawFailed(QString::fromStdString(e.what()));
        }
    }

    void paintGL() override {
        if (!m_renderer) {
            return;
        }
        QElapsedTimer timer;
        timer.start();
        const qreal ratio = devicePixelRatioF();
        const glm::ivec2 targetSize{int(width() * ratio), int(height() * ratio)};
        const bool nextBand = !m_frameIsNew && m_renderer->bandsPending();
        m_frameIsNew = false;
        if (!nextBand) {
            m_bandsMs = 0.0;
        }
        const std::string volumeMessage =
            m_renderer->draw(m_frame, defaultFramebufferObject(), targetSize, nextBand);
        m_bandsMs += double(timer.nsecsElapsed()) / 1e6;
        if (m_renderer->bandsPending()) {
            // The next band after the events that came meanwhile: a drag that starts now
            // replaces this frame with its own.
            update();
            return;
        }
        emit m_surface.volumeMessage(QString::fromStdString(volumeMessage));
        emit m_surface.frameDrawn(m_frame.scale, m_bandsMs);
    }

private:
    void releaseGl() {
        if (m_renderer && context()) {
            makeCurrent();
            m_renderer.reset();  // the last view to let go deletes the shared textures
            doneCurrent();
        }
    }

    GlSurface& m_surface;
    render::SharedVolumeSlot& m_volumeSlot;
    std::unique_ptr<render::ViewRenderer> m_renderer;
    core::ViewFrame m_frame;
    bool m_frameIsNew = false;  // set since the last paint: start it, not the next band
    double m_bandsMs = 0.0;     // the frame's time so far, over all its bands
};

GlSurface::GlSurface(render::SharedVolumeSlot& volumeSlot, QWidget* parent)
    : SceneSurface(parent), m_canvas(new GlCanvas(*this, volumeSlot)) {}

GlSurface::~GlSurface() = default;

void GlSurface::draw(core::ViewFrame frame) {
    m_canvas->setFrame(std::move(frame));
    m_canvas->update();
}

QImage GlSurface::drawNow(core::ViewFrame frame) {
    frame.bandMs = 0.0;  // the whole picture, now
    m_canvas->setFrame(std::move(frame));
    return m_canvas->grabFramebuffer();
}

std::optional<render::GpuLimits> GlSurface::gpuLimits() { return queryGpuLimits(m_canvas); }

bool GlSurface::framePending() const { return m_canvas->bandsPending(); }

QOpenGLWidget* GlSurface::canvas() const { return m_canvas; }

void GlSurface::resizeEvent(QResizeEvent* event) {
    SceneSurface::resizeEvent(event);
    m_canvas->setGeometry(rect());
}

}  // namespace voxscope::ui
