#include "ui/views/slice_planes_overlay.h"

#include <QPainter>
#include <QPolygonF>

#include "ui/document/scene_document.h"
#include "ui/views/slice_colours.h"

namespace voxscope::ui {

SlicePlanesOverlay::Outline SlicePlanesOverlay::outlineOf(
    const core::Volume& volume, const core::SlicePlane& plane,
    const std::function<QPointF(glm::dvec3)>& viewAtLocal) {
    const double right = plane.width - 0.5, bottom = plane.height - 0.5;
    const std::array<glm::dvec2, 4> corners{
        {{-0.5, -0.5}, {right, -0.5}, {right, bottom}, {-0.5, bottom}}};
    Outline outline;
    outline.colour = sliceColour(plane.normal);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 voxel =
            core::voxelAtPatient(volume, core::patientAtPixel(plane, corners[i]));
        outline.corners[i] = viewAtLocal(core::localAtVoxel(volume, voxel));
    }
    return outline;
}

SlicePlanesOverlay::SlicePlanesOverlay(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
}

void SlicePlanesOverlay::showPlanes(const SceneDocument& document,
                                    const std::function<QPointF(glm::vec3)>& viewAtWorld) {
    const auto& volume = document.loadedVolume().volume;
    const core::NodeId node = document.volumeNode();
    std::vector<Outline> outlines;
    if (volume && node != core::kNoNode) {
        const glm::dmat4 worldFromLocal(document.scene().worldMatrix(node));
        for (const core::SliceViewChoice& view : document.slices().views) {
            if (!view.axis) {
                continue;
            }
            const core::SlicePlane plane = core::slicePlaneAt(*volume, *view.axis, view.positionMm);
            outlines.push_back(outlineOf(*volume, plane, [&](glm::dvec3 local) {
                return viewAtWorld(glm::vec3(worldFromLocal * glm::dvec4(local, 1.0)));
            }));
        }
    }
    setOutlines(std::move(outlines));
}

void SlicePlanesOverlay::setOutlines(std::vector<Outline> outlines) {
    m_outlines = std::move(outlines);
    update();
}

void SlicePlanesOverlay::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    for (const Outline& outline : m_outlines) {
        painter.setPen(QPen(outline.colour, 1.5));
        painter.drawPolygon(QPolygonF(
            {outline.corners[0], outline.corners[1], outline.corners[2], outline.corners[3]}));
    }
}

}  // namespace voxscope::ui
