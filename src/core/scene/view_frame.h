#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>

#include "core/scene/render_settings.h"
#include "core/scene/scene.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// The volume data a view draws: shared with the document, never copied. The versions change
/// whenever the data (or the transfer function) does, so that a GPU copy knows when to upload.
struct ViewVolume {
    std::shared_ptr<const Volume> volume;  // null: no volume to draw
    /// Precomputed central differences; null for volumes too large for them.
    std::shared_ptr<const GradientVolume> gradients;
    /// For empty-space skipping; null draws the same picture without leaps.
    std::shared_ptr<const BrickGrid> bricks;
    std::uint64_t version = 0;
};

/// Everything one frame of a view draws, as a value: what (the scene, the selection, the volume
/// with its transfer function and settings), from where (view and projection matrices, OpenGL
/// clip space) and how big. A view surface is given one and asks nobody anything; a CPU frame
/// can be drawn from it on another thread while the document goes on changing.
struct ViewFrame {
    Scene scene;
    NodeId selected = kNoNode;
    NodeId volumeNode = kNoNode;
    ViewVolume volume;
    TransferFunction transferFunction;
    std::uint64_t transferVersion = 0;
    /// The raw values the function's entries span; none: the volume's defaultValueDomain.
    std::optional<ValueDomain> valueDomain;
    RenderSettings settings;

    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    bool orthographic = false;
    glm::ivec2 fullSize{1};  // device pixels of the whole view
    float scale = 1.0f;      // the fraction of fullSize per side this frame is drawn at
    /// Progressive refinement of a still view: the number of full-resolution frames of this
    /// same view already averaged into the picture; this one (jittered on by
    /// settings.jitterFrame) is averaged in with them. 0: a picture of its own.
    unsigned framesBefore = 0;
    /// Above 0: a full-resolution frame is drawn in bands of rows of about this many
    /// milliseconds each, over several calls, so that the window answers input between them
    /// (a big volume on software OpenGL took 2.5 s a frame). 0: all at once.
    double bandMs = 0.0;
    glm::vec3 background{0.0f};

    /// fullSize * scale, at least one pixel a side.
    glm::ivec2 drawSize() const;
    /// There is volume data and a volume node in the scene to place it.
    bool drawsVolume() const;
};

/// The two layers every picture of a view is made of. An implementation draws into its own
/// colour and depth (the GPU's textures, the CPU's images).
class ViewLayers {
public:
    virtual ~ViewLayers() = default;
    /// Clears to the background and draws the scene's primitives, the selection outlined, with
    /// their depth.
    virtual void drawOpaqueScene(const ViewFrame& frame) = 0;
    /// Ray-marches the volume over what drawOpaqueScene left: rays end at its depth.
    virtual void drawVolumeOverScene(const ViewFrame& frame) = 0;
};

/// The one place the compositing order is written: the opaque scene, then the volume over its
/// depth (when there is one to draw).
void composeView(ViewLayers& layers, const ViewFrame& frame);

}  // namespace voxscope::core
