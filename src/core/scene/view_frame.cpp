#include "core/scene/view_frame.h"

#include <algorithm>

namespace voxscope::core {

glm::ivec2 ViewFrame::drawSize() const {
    return glm::max(glm::ivec2(1), glm::ivec2(glm::vec2(fullSize) * scale));
}

bool ViewFrame::drawsVolume() const {
    return volume.volume && volumeNode != kNoNode && scene.contains(volumeNode);
}

void composeView(ViewLayers& layers, const ViewFrame& frame) {
    layers.drawOpaqueScene(frame);
    if (frame.drawsVolume()) {
        layers.drawVolumeOverScene(frame);
    }
}

}  // namespace voxscope::core
