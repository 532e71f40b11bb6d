#include "core/scene/volume_cut.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

namespace voxscope::core {

bool CropBox::isValid() const {
    for (int axis = 0; axis < 3; ++axis) {
        if (!(0.0f <= low[axis] && low[axis] < high[axis] && high[axis] <= 1.0f)) {
            return false;
        }
    }
    return true;
}

glm::vec3 cropFaceCentre(glm::vec3 extent, const CropBox& crop, int face) {
    const LocalBox box = croppedBox(extent, crop);
    glm::vec3 centre = 0.5f * (box.low + box.high);
    const int axis = face / 2;
    centre[axis] = face % 2 == 0 ? box.low[axis] : box.high[axis];
    return centre;
}

CropBox movedCropFace(const CropBox& crop, int face, float fraction) {
    CropBox moved = crop;
    const int axis = face / 2;
    if (face % 2 == 0) {
        moved.low[axis] =
            std::clamp(fraction, 0.0f, std::max(0.0f, crop.high[axis] - kMinCropWidth));
    } else {
        moved.high[axis] =
            std::clamp(fraction, std::min(1.0f, crop.low[axis] + kMinCropWidth), 1.0f);
    }
    return moved;
}

glm::vec3 clipPlaneAnchor(const ClipPlane& clip) {
    return clip.normal * (clip.distance / glm::dot(clip.normal, clip.normal));
}

}  // namespace voxscope::core
