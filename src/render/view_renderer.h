#pragma once

#include <glm/vec2.hpp>
#include <memory>
#include <optional>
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
    /// before it; returns once the GPU has finished, so a frame's time is the whole of it.
    /// Returns why the volume is not drawn (empty when it is, or there is none): the scene is
    /// drawn either way.
    ///
    /// A full-resolution frame with frame.bandMs > 0 is drawn in bands: this call draws its
    /// first rows only, and each further call with `nextBand` draws the next ones, until
    /// bandsPending() is false. Meanwhile the target shows the picture so far: the last one
    /// shown, with the rows drawn of the new one over it (none over a refinement frame, which
    /// joins the average once whole).
    std::string draw(const core::ViewFrame& frame, unsigned targetFramebuffer,
                     glm::ivec2 targetSize, bool nextBand = false);
    /// A frame drawn in bands is not yet whole.
    bool bandsPending() const { return m_bands.has_value(); }

private:
    struct Bands {
        core::ViewFrame frame;
        int doneRows = 0;       // from the top
        double msPerRow = 0.0;  // measured on the bands so far
    };
    /// Where the last picture shown came from, for what to show under a frame's first bands.
    enum class Shown { Nothing, Reduced, Average };

    void drawOpaqueScene(const core::ViewFrame& frame) override;
    void drawVolumeOverScene(const core::ViewFrame& frame) override;
    void drawWhole(const core::ViewFrame& frame, unsigned targetFramebuffer, glm::ivec2 targetSize);
    void drawNextBand(unsigned targetFramebuffer, glm::ivec2 targetSize);
    void showFinished(const core::ViewFrame& frame, const SceneFrame& drawn,
                      unsigned targetFramebuffer, glm::ivec2 targetSize);

    std::shared_ptr<SharedVolume> m_volume;
    std::unique_ptr<SceneRenderer> m_sceneRenderer;
    std::unique_ptr<VolumeRenderer> m_volumeRenderer;
    std::unique_ptr<SceneFrame> m_frame;      // frames drawn whole (reduced ones too)
    std::unique_ptr<SceneFrame> m_bandFrame;  // a full frame drawn in bands
    SceneFrame* m_drawing = nullptr;          // the one of the two the layers draw into
    std::unique_ptr<FrameAverage> m_average;  // of a still view's full-resolution frames
    std::optional<Bands> m_bands;
    int m_bandFirstRow = 0, m_bandEndRow = 0;  // GL rows the volume is drawn in (scissor)
    Shown m_shown = Shown::Nothing;
    std::string m_volumeMessage;  // of the frame being drawn
};

}  // namespace voxscope::render
