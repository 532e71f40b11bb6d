#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <memory>

#include "core/scene/render_settings.h"
#include "render/gl_object.h"
#include "render/ray_march_program.h"
#include "render/volume_textures.h"

namespace voxscope::render {

/// Where and how to draw the volume node this frame.
struct VolumeView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 worldFromLocal{1.0f};   // the node's model transform
    glm::ivec4 viewport{0, 0, 1, 1};  // x, y, width, height in framebuffer pixels
    GLuint sceneDepthTexture = 0;     // window-sized depth of opaque geometry, or 0 for none
    GLuint colourTexture = 0;  // the target's RGBA8 colour texture: the compute pipeline's image
};

/// The single-pass GPU ray marcher (ray_march.glsl), drawing the volume and transfer function of
/// its VolumeTextures, which several renderers (one per viewport context) may share. Two
/// pipelines march the same rays with the same GLSL: fragment (volume.frag on the box's faces)
/// and compute (volume.comp, one invocation per viewport pixel, OpenGL 4.3). Every method needs
/// the same current context as the constructor.
class VolumeRenderer {
public:
    /// textures: shared with other renderers of the share group, or null for its own.
    explicit VolumeRenderer(std::shared_ptr<VolumeTextures> textures = nullptr);

    VolumeTextures& textures() { return *m_textures; }

    /// Draws into the bound framebuffer (compute: into view.colourTexture), blending
    /// premultiplied colour with ONE, ONE_MINUS_SRC_ALPHA over what is there; restores the GL
    /// state it changes. Throws core::InputError when settings.pipeline is Compute and the
    /// context has no compute shaders or the view no colour texture.
    void draw(const VolumeView& view, const core::RenderSettings& settings) const;

    /// True when the context runs compute shaders (OpenGL 4.3 or ARB_compute_shader).
    static bool computeAvailable();

private:
    /// The variant (pipeline, mode, compositing, shading, skipping, ...) these settings take.
    RayMarchVariant variant(const core::RenderSettings& settings) const;
    /// The program of these settings' variant, built on first use and made current.
    const RayMarchProgram& useProgram(const core::RenderSettings& settings) const;
    void drawFragment(const VolumeView& view, const core::RenderSettings& settings) const;
    void drawCompute(const VolumeView& view, const core::RenderSettings& settings) const;
    void bindTextures(const VolumeView& view) const;
    void setUniforms(const RayMarchProgram& program, const VolumeView& view,
                     const core::RenderSettings& settings) const;
    void setGradientOpacityUniforms(const RayMarchProgram& program,
                                    const core::GradientOpacity& function) const;
    bool nearPlaneCutsBox(const VolumeView& view) const;
    bool useSkipping(const core::RenderSettings& settings) const;
    bool usePrecomputedGradients(const core::RenderSettings& settings) const;

    std::shared_ptr<VolumeTextures> m_textures;
    mutable std::map<RayMarchVariant, RayMarchProgram> m_programs;
    VertexArray m_boxArray;
    Buffer m_boxVertices, m_boxIndices;
};

}  // namespace voxscope::render
