#include "core/cpu/volume_scene.h"

namespace voxscope::core {

SceneWithGradients::SceneWithGradients(const VolumeScene& scene, const RenderSettings& settings)
    : m_scene(scene) {
    if (readsPrecomputedGradients(settings) && !scene.gradients) {
        m_scene.gradients = &m_own.emplace(scene.volume);
    }
}

}  // namespace voxscope::core
