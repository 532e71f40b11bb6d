#pragma once

#include <glm/vec2.hpp>
#include <memory>
#include <string>

#include "core/scene/view_frame.h"

namespace voxscope::render {

class FrameAverage;
class SceneFrame;
class SceneRenderer;
class SharedVolume;
class VolumeRenderer;

/// Draws a view's frames with OpenGL (core::composeView's order): the opaque scene into the
/// view's own colour and depth textures, the volume over it reading that depth, then the
/// picture into the target framebuffer, scaled up from a reduced resolution. One per context:
/// made, used and destroyed with that context current. No epoxy in this header, so that ui
/// includes it beside Qt's OpenGL headers.
class ViewRenderer final : private core::ViewLayers {
public:
    /// Throws core::InputError when a shader does not compile.
    explicit ViewRenderer(std::shared_ptr<SharedVolume> volume);
    ~ViewRenderer() override;

    /// Draws `frame` at frame.drawSize() and copies it to `targetFramebuffer` (a GL framebuffer
    /// name) of targetSize pixels: a full-resolution frame averaged with the frame.framesBefore
    /// before it; returns once the GPU has finished, so a frame's time is the
    /// whole of it. Returns why the volume is not drawn (empty when it is, or there is none):
    /// the scene is drawn either way.
    std::string draw(const core::ViewFrame& frame, unsigned targetFramebuffer,
                     glm::ivec2 targetSize);

private:
    void drawOpaqueScene(const core::ViewFrame& frame) override;
    void drawVolumeOverScene(const core::ViewFrame& frame) override;

    std::shared_ptr<SharedVolume> m_volume;
    std::unique_ptr<SceneRenderer> m_sceneRenderer;
    std::unique_ptr<VolumeRenderer> m_volumeRenderer;
    std::unique_ptr<SceneFrame> m_frame;
    std::unique_ptr<FrameAverage> m_average;  // of a still view's full-resolution frames
    std::string m_volumeMessage;              // of the frame being drawn
};

}  // namespace voxscope::render
