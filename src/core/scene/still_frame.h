#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <memory>

#include "core/scene/camera.h"
#include "core/scene/render_settings.h"
#include "core/scene/scene.h"
#include "core/scene/view_frame.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// The volume data every picture of a command needs, made once for all its frames and the
/// same for every renderer: bricks for empty-space skipping where the settings skip, and the
/// precomputed gradients where the settings read them (readsPrecomputedGradients) and the
/// volume has no more than GradientVolume::kMaxVoxelsByDefault voxels. Without them the CPU
/// casters take central differences on the fly; the GPU's textures make their own up to
/// GradientVolume::kMaxVoxels.
ViewVolume stillVolume(std::shared_ptr<const Volume> volume, const RenderSettings& settings);

/// A scene of one volume node, placed as the application places a volume opened alone (a
/// patient volume in section 5's world axes, a raw file unturned); `node` receives its id.
Scene volumeAloneScene(const Volume& volume, NodeId& node);

/// Where a still picture is seen from, and how big it is.
struct StillView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    bool orthographic = false;
    glm::ivec2 size{1};
};

/// The view of an orbit camera at width x height pixels.
StillView orbitView(const OrbitCamera& camera, int width, int height);

/// A whole frame of the scene at full resolution with nothing selected, the volume at
/// `volumeNode`, over the settings' background: what a view draws, as a value.
ViewFrame stillFrame(Scene scene, NodeId volumeNode, ViewVolume volume,
                     const TransferFunction& transferFunction, ValueDomain domain,
                     const RenderSettings& settings, const StillView& view);

}  // namespace voxscope::core
