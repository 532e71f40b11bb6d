#pragma once

#include <glm/mat4x4.hpp>
#include <optional>
#include <vector>

#include "core/base/image.h"
#include "core/scene/camera.h"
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

/// The CPU reference ray marcher: the oracle of the GPU path, written to mirror the shader
/// function by function (intersectBox, sampleVolume, classify, correctOpacity, gradientAt,
/// shade, compositing) with the constants of shaders/ray_march_constants.glsl.
///
/// Each pixel's rgb is the volume composited over settings.background; its alpha is the
/// volume's own accumulated opacity (0 where the ray missed), so tests can read both.
/// Rows are shared out over `threads` threads (0: one per hardware thread).
Image renderCpu(const VolumeScene& scene, const OrbitCamera& camera, const RenderSettings& settings,
                int width, int height, int threads = 0);

/// The opaque scene a volume is drawn into: its colours, and its window depth per pixel in
/// [0, 1] as OpenGL stores it (1 where nothing was drawn), both width x height, row 0 at the
/// top. Rays end where the scene's surfaces lie, and the volume is composited over its colours.
struct OpaqueLayer {
    const Image& colour;
    const std::vector<float>& depth;
};

/// The same for any camera given as view and projection matrices (OpenGL clip space), and,
/// when `under` is given, into that opaque scene instead of over settings.background, as the
/// GPU path does with the scene's depth texture.
Image renderCpu(const VolumeScene& scene, const glm::mat4& view, const glm::mat4& projection,
                const RenderSettings& settings, int width, int height, int threads = 0,
                const OpaqueLayer* under = nullptr);

/// The fraction in [0, 1) by which jitter moves the first sample of pixel (column, row) in
/// frame `frame` of an accumulation (RenderSettings::jitterFrame): a fixed integer hash, so
/// jittered images are reproducible, and each further frame moves it on by the golden ratio
/// (mod 1). Defined by the shaders' own code (shaders/jitter_fraction.glsl), so the GPU
/// jitters each pixel by exactly the same fraction.
float jitterFraction(unsigned column, unsigned row, unsigned frame = 0);

/// Where a world ray first sees the volume as the picture shows it: the world distance along
/// the ray (unit direction) of the first sample at which the opacity composited front to back
/// reaches `opacity` (DVR), or of the ray's largest value where its transfer-function opacity
/// reaches `opacity` (MIP); nullopt where the ray stays more transparent than that. Samples at
/// the segment centres, as renderCpu without jitter. For picking.
std::optional<float> visibleDistance(const VolumeScene& scene, const RenderSettings& settings,
                                     const Ray& worldRay, float opacity);

/// The value a world ray shows most (raw stored units), for a click that adds a transfer-function
/// peak: in DVR the sampled value where the opacity composited front to back first reaches half
/// of the ray's final opacity; in MIP the ray's largest value; where the ray shows little (final
/// opacity under kSeenOpacity: the picture there is mostly background), its largest value too,
/// so that a click on a structure the function hides still finds it, and a click beside the
/// object does not pick the faint haze of air. Samples as visibleDistance does; nullopt where
/// the ray misses the (cut) box.
std::optional<float> halfOpacityValue(const VolumeScene& scene, const RenderSettings& settings,
                                      const Ray& worldRay);
inline constexpr float kSeenOpacity = 0.1f;

}  // namespace voxscope::core
