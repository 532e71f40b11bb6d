#pragma once

#include <cstdint>
#include <optional>

#include "core/transfer/transfer_function.h"
#include "core/volume/brick_grid.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"
#include "core/volume/volume_geometry.h"
#include "render/gl_object.h"

namespace voxscope::core {
class GradientVolume;
}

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
    /// Back to a one-voxel volume of 0, letting go of the last volume's GPU copy: what draws
    /// before any volume and after one is closed.
    void clearVolume();
    /// Re-uploads the 1D texture and the bricks' occupancy (a few kB), nothing else.
    void setTransferFunction(const core::TransferFunction& transferFunction);
    void setValueDomain(core::ValueDomain domain);

    GLuint volumeTexture() const { return m_volume.id(); }
    GLuint transferTexture() const { return m_transfer.id(); }
    /// Per brick (core::BrickGrid): R8UI, 0 where the transfer function can show something,
    /// else the Chebyshev distance to the nearest such brick (BrickGrid::emptyDistance).
    GLuint occupancyTexture() const { return m_occupancy.id(); }
    /// Per brick: RG32F, the smallest and largest raw value a sample in it can read (MIP and
    /// the isosurface leap by them).
    GLuint brickRangeTexture() const { return m_brickRange.id(); }
    glm::ivec3 brickCount() const { return m_bricks->brickCount(); }
    /// Uploads the precomputed gradients of the volume last given to setVolume (which it must
    /// be), once per volume: 4 bytes a voxel, so only when a render reads them
    /// (core::readsPrecomputedGradients). `precomputed`: the gradients made already (by the
    /// loader's thread), or null to make them here. Nothing for volumes of more than
    /// core::GradientVolume::kMaxVoxels.
    void prepareGradients(const core::Volume& volume,
                          const core::GradientVolume* precomputed = nullptr);
    /// RGBA8 per voxel, core::GradientVolume's encoding; 0 until prepareGradients, or where the
    /// volume is too large (shading then computes gradients on the fly).
    GLuint gradientTexture() const { return m_gradients.id(); }
    /// The value range the gradient texels' lengths are fractions of.
    float gradientValueRange() const { return m_gradientValueRange; }
    /// The share of bricks the current transfer function makes fully transparent.
    float emptyBrickFraction() const { return m_emptyFraction; }
    /// The volume's stored [min, max] and its data units (for the iso value).
    core::ValueRange valueRange() const { return m_valueRange; }
    const core::DataUnits& units() const { return m_units; }
    /// The largest raw value in the volume: no sample can read more.
    float valueMax() const { return float(m_valueRange.max); }
    const core::VolumeGeometry& geometry() const { return m_geometry; }
    float valueScale() const { return m_valueScale; }
    core::ValueDomain domain() const { return m_domain; }

private:
    void uploadOccupancy();

    Texture m_volume, m_transfer, m_occupancy, m_brickRange, m_gradients;
    float m_gradientValueRange = 1.0f;
    bool m_gradientsPrepared = false;  // for the current volume
    std::optional<core::BrickGrid> m_bricks;
    core::TransferFunction m_function;
    float m_emptyFraction = 0.0f;
    core::VolumeGeometry m_geometry;
    float m_valueScale = 255.0f;
    core::ValueRange m_valueRange;
    core::DataUnits m_units;
    core::ValueDomain m_domain;
};

}  // namespace voxscope::render
