#include "ui/views/interaction/crosshair_pick.h"

#include <QMouseEvent>
#include <glm/matrix.hpp>

#include "core/volume/volume_slice.h"
#include "ui/document/scene_document.h"

namespace voxscope::ui {

bool CrosshairPick::press(const ViewContext& context, const QMouseEvent& event) {
    SceneDocument& document = context.document;
    if (event.button() != Qt::LeftButton || !(event.modifiers() & Qt::ShiftModifier) ||
        !document.showsSlices()) {
        return false;
    }
    const core::Ray ray = context.view.rayAt(event.position());
    const auto& volume = document.loadedVolume().volume;
    const core::NodeId node = document.volumeNode();
    const auto hit = document.pick(ray);
    if (!volume || !hit || hit->node != node) {
        return false;
    }
    const glm::vec3 world = ray.origin + hit->distance * ray.direction;
    const glm::vec4 local =
        glm::inverse(document.scene().worldMatrix(node)) * glm::vec4(world, 1.0f);
    document.setCrosshair(
        core::patientAtVoxel(*volume, core::voxelAtLocal(*volume, glm::dvec3(local))));
    return true;
}

}  // namespace voxscope::ui
