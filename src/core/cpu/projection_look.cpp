#include "core/cpu/projection_look.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/cpu/ray_steps.h"
#include "core/cpu/reference_march.h"
#include "core/scene/still_frame.h"

namespace voxscope::core {

using namespace reference;

bool isProjection(RenderMode mode) {
    return mode == RenderMode::MaximumIntensityProjection ||
           mode == RenderMode::MinimumIntensityProjection ||
           mode == RenderMode::AverageIntensityProjection;
}

std::vector<float> projectedValues(const VolumeScene& scene, const RenderSettings& settings,
                                   const glm::mat4& worldFromClip, int side) {
    VolumeScene plain = scene;
    plain.bricks = nullptr;  // every sample is read: leaps would save nothing
    const MarchContext context = makeContext(plain, settings);
    std::vector<float> values;
    values.reserve(std::size_t(side) * std::size_t(side));
    for (int row = 0; row < side; ++row) {
        for (int column = 0; column < side; ++column) {
            const Ray worldRay = rayThroughPixel(worldFromClip, column, row, side, side);
            const Ray ray{glm::vec3(context.localFromWorld * glm::vec4(worldRay.origin, 1.0f)),
                          glm::normalize(glm::mat3(context.localFromWorld) * worldRay.direction)};
            glm::vec2 span = intersectBox(ray, context);
            span.x = std::max(span.x, 0.0f);
            if (span.x < span.y && sampleCount(span, context.stepLocal) > 0) {
                values.push_back(projectedValue(context, ray, span, 0.5f));
            }
        }
    }
    return values;
}

std::optional<ValueDomain> projectionWindow(std::vector<float> values) {
    if (values.empty()) {
        return std::nullopt;
    }
    const auto valueAt = [&](double fraction) {
        const auto at =
            values.begin() + std::ptrdiff_t(std::floor(fraction * double(values.size() - 1)));
        std::nth_element(values.begin(), at, values.end());
        return *at;
    };
    const float low = valueAt(kProjectionWindowTail);
    const float high = valueAt(1.0 - kProjectionWindowTail);
    if (!(high > low)) {
        return std::nullopt;
    }
    return ValueDomain{low, high};
}

std::optional<ValueDomain> projectionWindowOf(const Volume& volume, const RenderSettings& settings,
                                              const OrbitCamera& camera, glm::ivec2 size) {
    NodeId node = kNoNode;
    const Scene scene = volumeAloneScene(volume, node);
    const StillView view = orbitView(camera, size.x, size.y);
    // The function does not change what a projection samples; any will do.
    const TransferFunction function;
    const VolumeScene volumeScene{volume, function, defaultValueDomain(volume),
                                  scene.worldMatrix(node)};
    return projectionWindow(projectedValues(
        volumeScene, settings, glm::inverse(view.projection * view.view), kProjectionWindowGrid));
}

TransferFunction opaqueGreyRamp() {
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        const float grey = float(i) / float(kTransferEntryCount - 1);
        function.setEntry(i, {grey, grey, grey, 1.0f});
    }
    return function;
}

}  // namespace voxscope::core
