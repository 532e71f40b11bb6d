#pragma once

#include <QtGlobal>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>

#include "core/base/image.h"
#include "core/scene/render_settings.h"
#include "core/scene/scene.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/volume.h"

namespace voxscope::ui {

class SceneDocument;

/// Everything one CPU frame of a view reads, copied or shared out of the document, so that it
/// can be drawn on another thread while the document goes on changing.
struct CpuViewJob {
    core::Scene scene;
    core::NodeId selected = core::kNoNode;
    core::NodeId volumeNode = core::kNoNode;
    std::shared_ptr<const core::Volume> volume;  // null: no volume to draw
    std::shared_ptr<const core::GradientVolume> gradients;
    std::shared_ptr<const core::BrickGrid> bricks;
    core::TransferFunction transferFunction;
    core::RenderSettings settings;
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    bool orthographic = false;
    int width = 1;
    int height = 1;
    glm::vec3 background{0.0f};

    /// The scene's primitives with the selection outlined (core::rasterizeScene), then the
    /// volume ray-marched into them (core::renderCpu with the primitives' depth), as the GPU
    /// path draws them. Row 0 at the top.
    core::Image draw() const;
};

/// What the views share to draw on the CPU where OpenGL 3.3 is missing (the counterpart of
/// GpuShare): the document's volume cut into bricks for empty-space skipping, made once per
/// volume.
class CpuShare {
public:
    /// A frame of the document as it is now, seen through these matrices.
    CpuViewJob job(const SceneDocument& document, const glm::mat4& view,
                   const glm::mat4& projection, bool orthographic, int width, int height,
                   glm::vec3 background);

private:
    quint64 m_volumeVersion = 0;
    std::shared_ptr<const core::BrickGrid> m_bricks;
};

}  // namespace voxscope::ui
