#pragma once

#include <glm/mat4x4.hpp>
#include <optional>

#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"

namespace voxscope::core {

class BrickGrid;

/// What the ray marcher needs to know about the volume node it draws.
struct VolumeScene {
    const Volume& volume;
    const TransferFunction& transferFunction;
    ValueDomain domain;
    glm::mat4 worldFromLocal{1.0f};  // the node's model transform
    /// When given, rays leap over bricks that cannot change the picture: DVR over bricks the
    /// transfer function makes fully transparent, MIP over bricks whose maximum is no larger
    /// than the ray's so far. The image stays exactly the same.
    const BrickGrid* bricks = nullptr;
    /// The volume's precomputed gradients, for settings that read them
    /// (readsPrecomputedGradients); when null, renderCpu computes them for the call.
    const GradientVolume* gradients = nullptr;
};

/// A VolumeScene with the precomputed gradients its settings read: the scene's own, or, where
/// it lends none, made here for as long as this lives (so a renderer's call makes them once).
class SceneWithGradients {
public:
    SceneWithGradients(const VolumeScene& scene, const RenderSettings& settings);
    SceneWithGradients(const SceneWithGradients&) = delete;
    SceneWithGradients& operator=(const SceneWithGradients&) = delete;
    const VolumeScene& scene() const { return m_scene; }

private:
    std::optional<GradientVolume> m_own;
    VolumeScene m_scene;
};

}  // namespace voxscope::core
