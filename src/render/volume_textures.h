#pragma once

#include "core/transfer_function.h"
#include "core/value_domain.h"
#include "core/volume.h"
#include "core/volume_geometry.h"
#include "render/gl_object.h"

namespace voxscope::render {

/// The GPU copy of a volume and its transfer function: a 3D texture (R8 or R16, linear, clamp
/// to edge) and a 1D texture of 256 RGBA32F texels. Textures are shared between the contexts
/// of one share group (Qt::AA_ShareOpenGLContexts), so several viewports hold one of these
/// through a shared_ptr and the volume is uploaded once. Every method needs a context of that
/// group current, the destructor too.
class VolumeTextures {
public:
    VolumeTextures();

    /// Uploads the volume and takes its default domain. Throws core::InputError when a side
    /// exceeds GL_MAX_3D_TEXTURE_SIZE.
    void setVolume(const core::Volume& volume);
    /// Re-uploads only the 1D texture.
    void setTransferFunction(const core::TransferFunction& transferFunction);
    void setValueDomain(core::ValueDomain domain) { m_domain = domain; }

    GLuint volumeTexture() const { return m_volume.id(); }
    GLuint transferTexture() const { return m_transfer.id(); }
    const core::VolumeGeometry& geometry() const { return m_geometry; }
    float valueScale() const { return m_valueScale; }
    core::ValueDomain domain() const { return m_domain; }

private:
    Texture m_volume, m_transfer;
    core::VolumeGeometry m_geometry;
    float m_valueScale = 255.0f;
    core::ValueDomain m_domain;
};

}  // namespace voxscope::render
