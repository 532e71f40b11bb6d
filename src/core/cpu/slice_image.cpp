#include "core/cpu/slice_image.h"

#include <algorithm>
#include <cmath>

namespace voxscope::core {

Image sliceImage(const Volume& volume, const SlicePlane& plane, const std::vector<float>& stored,
                 WindowLevel window) {
    Image image(plane.width, plane.height, {0.0f, 0.0f, 0.0f, 1.0f});
    const DataUnits& units = volume.units();
    const double bottom = window.level - 0.5 * window.width;
    for (std::size_t i = 0; i < stored.size(); ++i) {
        if (!std::isnan(stored[i])) {
            const float grey =
                float(std::clamp((units.value(stored[i]) - bottom) / window.width, 0.0, 1.0));
            image.pixels[i] = {grey, grey, grey, 1.0f};
        }
    }
    return image;
}

Image sliceImage(const Volume& /*volume: the domain carries its range*/, const SlicePlane& plane,
                 const std::vector<float>& stored, const TransferFunction& function,
                 ValueDomain domain) {
    Image image(plane.width, plane.height, {0.0f, 0.0f, 0.0f, 1.0f});
    for (std::size_t i = 0; i < stored.size(); ++i) {
        if (!std::isnan(stored[i])) {
            image.pixels[i] = glm::vec4(glm::vec3(function.classify(stored[i], domain)), 1.0f);
        }
    }
    return image;
}

}  // namespace voxscope::core
