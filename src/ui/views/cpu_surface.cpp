#include "ui/views/cpu_surface.h"

#include <QElapsedTimer>
#include <QPainter>

#include "core/cpu/cpu_view_layers.h"
#include "ui/views/cpu_frame_drawer.h"

namespace voxscope::ui {

CpuSurface::CpuSurface(QWidget* parent) : SceneSurface(parent), m_drawer(new CpuFrameDrawer(this)) {
    setAttribute(Qt::WA_OpaquePaintEvent);  // every pixel is painted by the frame
    connect(m_drawer, &CpuFrameDrawer::drawn, this, [this](double ms, float scale) {
        emit frameDrawn(scale, ms);
        update();
    });
}

CpuSurface::~CpuSurface() = default;

void CpuSurface::draw(core::ViewFrame frame) {
    m_background = frame.background;
    m_drawer->request(std::move(frame));
}

QImage CpuSurface::drawNow(core::ViewFrame frame) {
    // Here and now, on this thread, as QOpenGLWidget::grabFramebuffer draws.
    QElapsedTimer timer;
    timer.start();
    QImage picture = CpuFrameDrawer::toQImage(core::drawViewOnCpu(frame));
    emit frameDrawn(frame.scale, double(timer.nsecsElapsed()) / 1e6);
    return picture;
}

bool CpuSurface::framePending() const { return m_drawer->isBusy(); }

bool CpuSurface::isDrawing() const { return m_drawer->isDrawing(); }

void CpuSurface::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    const QImage& picture = m_drawer->latest();
    if (picture.isNull()) {
        painter.fillRect(rect(), QColor::fromRgbF(m_background.r, m_background.g, m_background.b));
        return;
    }
    painter.setRenderHint(QPainter::SmoothPixmapTransform, picture.width() < width());
    painter.drawImage(rect(), picture);
}

}  // namespace voxscope::ui
