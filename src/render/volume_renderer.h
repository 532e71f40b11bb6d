#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>

#include "core/render_settings.h"
#include "render/gl_object.h"
#include "render/volume_textures.h"

namespace voxscope::render {

/// Where and how to draw the volume node this frame.
struct VolumeView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 worldFromLocal{1.0f};   // the node's model transform
    glm::ivec4 viewport{0, 0, 1, 1};  // x, y, width, height in framebuffer pixels
    GLuint sceneDepthTexture = 0;     // window-sized depth of opaque geometry, or 0 for none
};

/// The single-pass GPU ray marcher (shaders/volume.frag + ray_march.glsl), drawing the volume
/// and transfer function of its VolumeTextures, which several renderers (one per viewport
/// context) may share. Every method needs the same current context as the constructor.
class VolumeRenderer {
public:
    /// textures: shared with other renderers of the share group, or null for its own.
    explicit VolumeRenderer(std::shared_ptr<VolumeTextures> textures = nullptr);

    VolumeTextures& textures() { return *m_textures; }

    /// Draws into the bound framebuffer, blending premultiplied colour with ONE,
    /// ONE_MINUS_SRC_ALPHA over what is there; restores the GL state it changes.
    void draw(const VolumeView& view, const core::RenderSettings& settings) const;

private:
    void setUniforms(const VolumeView& view, const core::RenderSettings& settings) const;
    bool nearPlaneCutsBox(const VolumeView& view) const;
    bool useSkipping(const core::RenderSettings& settings) const;

    std::shared_ptr<VolumeTextures> m_textures;
    Program m_program;
    VertexArray m_boxArray;
    Buffer m_boxVertices, m_boxIndices;
};

}  // namespace voxscope::render
