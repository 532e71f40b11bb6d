#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/render_settings.h"
#include "core/transfer_function.h"
#include "core/value_domain.h"
#include "core/volume.h"
#include "core/volume_geometry.h"
#include "render/gl_object.h"

namespace voxscope::render {

/// Where and how to draw the volume node this frame.
struct VolumeView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 worldFromLocal{1.0f};   // the node's model transform
    glm::ivec4 viewport{0, 0, 1, 1};  // x, y, width, height in framebuffer pixels
    GLuint sceneDepthTexture = 0;     // window-sized depth of opaque geometry, or 0 for none
};

/// The single-pass GPU ray marcher (shaders/volume.frag + ray_march.glsl). The volume is a 3D
/// texture uploaded once by setVolume; a transfer-function change re-uploads only its 1D
/// texture. Every method needs the same current context as the constructor.
class VolumeRenderer {
public:
    VolumeRenderer();

    /// Uploads the volume (R8 or R16, linear, clamp to edge) and takes its default domain.
    /// Throws core::InputError when a side exceeds GL_MAX_3D_TEXTURE_SIZE.
    void setVolume(const core::Volume& volume);
    void setTransferFunction(const core::TransferFunction& transferFunction);
    void setValueDomain(core::ValueDomain domain) { m_domain = domain; }
    bool hasVolume() const { return static_cast<bool>(m_volumeTexture); }

    /// Draws into the bound framebuffer, blending premultiplied colour with ONE,
    /// ONE_MINUS_SRC_ALPHA over what is there; restores the GL state it changes.
    void draw(const VolumeView& view, const core::RenderSettings& settings) const;

private:
    void setUniforms(const VolumeView& view, const core::RenderSettings& settings) const;
    bool nearPlaneCutsBox(const VolumeView& view) const;

    Program m_program;
    VertexArray m_boxArray;
    Buffer m_boxVertices, m_boxIndices;
    Texture m_volumeTexture, m_transferTexture;
    core::VolumeGeometry m_geometry;
    float m_valueScale = 255.0f;
    core::ValueDomain m_domain;
};

}  // namespace voxscope::render
