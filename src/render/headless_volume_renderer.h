#pragma once

#include <memory>
#include <string>

#include "core/base/image.h"
#include "core/scene/camera.h"
#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/volume.h"
#include "render/headless_context.h"
#include "render/offscreen_target.h"
#include "render/volume_renderer.h"

namespace voxscope::render {

/// The GPU ray marcher without a window: its own headless context, the volume renderer and an
/// offscreen target. What `voxscope render` and `bench` and the GL tests use.
class HeadlessVolumeRenderer {
public:
    HeadlessVolumeRenderer(int width, int height);

    /// gradients: also precompute the volume's gradients, which shaded draws with
    /// core::Gradients::Precomputed read (without them they compute gradients on the fly).
    void upload(const core::Volume& volume, const core::TransferFunction& transferFunction,
                bool gradients = true);
    /// Replaces the default domain setVolume chose (a user window).
    void setValueDomain(core::ValueDomain domain) { m_renderer.textures().setValueDomain(domain); }
    /// Clears to the background (alpha 0) and draws one frame; returns without waiting.
    /// worldFromLocal: the volume node's transform. sceneDepthTexture: a target-sized depth
    /// texture of opaque geometry, or 0 for none.
    void draw(const core::OrbitCamera& camera, const core::RenderSettings& settings,
              const glm::mat4& worldFromLocal = glm::mat4(1.0f), GLuint sceneDepthTexture = 0);
    /// Waits until the GPU has finished every command so far.
    void finish() const;
    /// The last frame: rgb composited over the background, alpha the volume's opacity (as the
    /// CPU reference gives it).
    core::Image read() const { return m_target.readColour(); }

    std::string glRenderer() const { return m_context.renderer(); }
    int width() const { return m_target.width(); }
    int height() const { return m_target.height(); }

private:
    HeadlessContext m_context;
    OffscreenTarget m_target;
    VolumeRenderer m_renderer;
};

}  // namespace voxscope::render
