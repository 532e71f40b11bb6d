#include <QMouseEvent>
#include <glm/matrix.hpp>

#include "core/volume/volume_slice.h"
#include "ui/document/scene_document.h"
#include "ui/views/interaction/interactions.h"

namespace voxscope::ui {

namespace {

class CrosshairPick final : public ModifiedLeftGesture<Qt::ShiftModifier> {
public:
    bool begin(const ViewContext& context, const QMouseEvent& event) override {
        SceneDocument& document = context.document;
        if (!document.showsSlices()) {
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
};

}  // namespace

std::unique_ptr<ViewInteraction> makeCrosshairPick() { return std::make_unique<CrosshairPick>(); }

}  // namespace voxscope::ui
