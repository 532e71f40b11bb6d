#include "ui/views/view_grid.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QGridLayout>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/scene/framing.h"
#include "ui/document/scene_document.h"
#include "ui/views/cpu_surface.h"
#include "ui/views/gl_surface.h"
#include "ui/views/view_key_router.h"

namespace voxscope::ui {

ViewGrid::ViewGrid(SceneDocument& document, const QString& cpuReason, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    const core::ViewKind kinds[] = {core::ViewKind::Perspective, core::ViewKind::Top,
                                    core::ViewKind::Front, core::ViewKind::Side};
    for (int i = 0; i < kViewCount; ++i) {
        SceneSurface* surface = cpuReason.isEmpty()
                                    ? static_cast<SceneSurface*>(new GlSurface(m_sharedVolume))
                                    : new CpuSurface;
        m_viewports[i] = new ViewportWidget(document, surface, kinds[i]);
        layout->addWidget(m_viewports[i], i / 2, i % 2);
        connect(m_viewports[i], &ViewportWidget::frameTimed, this, &ViewGrid::frameTimed);
        connect(m_viewports[i], &ViewportWidget::peakRequested, this, &ViewGrid::peakRequested);
        connect(m_viewports[i], &ViewportWidget::slicePeakRequested, this,
                &ViewGrid::addPeakFromSlice);
    }
    m_viewports[0]->setFocus();
    new ViewKeyRouter({m_viewports.begin(), m_viewports.end()}, this);
}

ViewportWidget* ViewGrid::activeViewport() const {
    for (ViewportWidget* viewport : m_viewports) {
        if (viewport->hasFocus()) {
            return viewport;
        }
    }
    return m_viewports[0];
}

void ViewGrid::addPeakFromSlice(double dataValue) {
    QElapsedTimer clock;
    clock.start();
    const quint64 versionBefore = m_document.transferVersion();
    emit peakRequested(dataValue);
    if (m_document.transferVersion() == versionBefore) {
        return;  // nothing changed, no frame to time
    }
    for (ViewportWidget* viewport : m_viewports) {
        if (viewport->isVisible() && !viewport->showsSlice()) {
            viewport->timeNextFrameFrom(clock);
        }
    }
}

void ViewGrid::setTool(Tool tool) {
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setTool(tool);
    }
}

void ViewGrid::setLegendVisible(bool visible) {
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setLegendVisible(visible);
    }
}

void ViewGrid::setSingleView(bool single) {
    m_singleView = single;
    ViewportWidget* active = activeViewport();
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setVisible(!single || viewport == active);
    }
}

void ViewGrid::frameSelection() {
    const core::NodeId id = m_document.selected();
    if (id == core::kNoNode) {
        frameAll();
        return;
    }
    const core::BoundingSphere bounds = core::nodeBounds(m_document.scene(), id);
    frame(bounds.centre, bounds.radius);
}

void ViewGrid::frameAll() {
    const std::optional<core::BoundingSphere> bounds = core::sceneBounds(m_document.scene());
    if (!bounds) {
        resetCameras();
        return;
    }
    frame(bounds->centre, bounds->radius);
}

namespace {

// The sphere's extreme points along the camera's axes all lie in front of it and inside the
// view's clip square.
bool showsWhole(const ViewportWidget& view, const core::BoundingSphere& sphere) {
    const glm::mat4 viewFromWorld = view.camera().viewMatrix();
    const glm::mat4 clipFromWorld = view.camera().projectionMatrix(view.aspect()) * viewFromWorld;
    const glm::mat3 worldFromView = glm::transpose(glm::mat3(viewFromWorld));
    for (int axis = 0; axis < 3; ++axis) {
        for (const float side : {-1.0f, 1.0f}) {
            const glm::vec3 point = sphere.centre + side * sphere.radius * worldFromView[axis];
            const glm::vec4 clip = clipFromWorld * glm::vec4(point, 1.0f);
            if (!(clip.w > 0.0f) || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) {
                return false;
            }
        }
    }
    return true;
}

}  // namespace

void ViewGrid::frameAllWhereOutOfView(core::NodeId id) {
    const core::BoundingSphere node = core::nodeBounds(m_document.scene(), id);
    const std::optional<core::BoundingSphere> all = core::sceneBounds(m_document.scene());
    for (ViewportWidget* viewport : m_viewports) {
        if (all && !showsWhole(*viewport, node)) {
            viewport->camera().frame(all->centre, all->radius, viewport->aspect());
            viewport->redraw();
        }
    }
}

void ViewGrid::frame(glm::vec3 centre, float radius) {
    for (ViewportWidget* viewport : m_viewports) {
        viewport->camera().frame(centre, radius, viewport->aspect());
        viewport->redraw();
    }
}

void ViewGrid::resetCameras() {
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setCamera(core::ViewCamera::standard(viewport->camera().kind));
    }
}

void ViewGrid::home() {
    resetCameras();
    frameAll();
}

void ViewGrid::lookFrom(float azimuth, float elevation) {
    core::ViewCamera camera = m_viewports[0]->camera();
    camera.orbit.azimuthDeg = azimuth;
    camera.orbit.elevationDeg = elevation;
    m_viewports[0]->setCamera(camera);
}

std::vector<core::ViewCamera> ViewGrid::cameras() const {
    std::vector<core::ViewCamera> views;
    for (const ViewportWidget* viewport : m_viewports) {
        views.push_back(viewport->camera());
    }
    return views;
}

bool ViewGrid::setCameras(const std::vector<core::ViewCamera>& cameras) {
    if (cameras.size() != m_viewports.size()) {
        return false;
    }
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        m_viewports[i]->setCamera(cameras[i]);
    }
    return true;
}

bool ViewGrid::framesPending() const {
    return std::any_of(m_viewports.begin(), m_viewports.end(), [](const ViewportWidget* view) {
        return view->isVisible() && view->framePending();
    });
}

void ViewGrid::waitForFrames() {
    constexpr int kLongestWaitMs = 120000;
    QElapsedTimer waited;
    waited.start();
    while (framesPending() && waited.elapsed() < kLongestWaitMs) {
        QEventLoop loop;
        QTimer::singleShot(20, &loop, &QEventLoop::quit);
        loop.exec();
    }
}

}  // namespace voxscope::ui
