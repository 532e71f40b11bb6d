#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string_view>

#include "core/scene/volume_cut.h"
#include "core/transfer/gradient_opacity.h"

namespace voxscope::core {

class Volume;
struct ValueRange;
struct DataUnits;

/// DVR composites classified samples; the projections take one value per ray (the largest,
/// the smallest, or the mean of the samples inside the volume) and show its transfer-function
/// colour; the isosurface shows the first place along the ray where the value crosses the iso
/// value, Phong-shaded, opaque, in the transfer function's colour at the iso value.
enum class RenderMode {
    DirectVolumeRendering,
    MaximumIntensityProjection,
    MinimumIntensityProjection,
    AverageIntensityProjection,
    Isosurface,
};
/// The --mode and scene-file names: "dvr", "mip", "minip", "average", "iso", in RenderMode's
/// order.
const char* renderModeName(RenderMode mode);
/// The mode of a name renderModeName gives; nullopt for any other word.
std::optional<RenderMode> renderModeNamed(std::string_view name);
enum class Compositing { FrontToBack, BackToFront };
/// Where a shaded sample's central-difference gradient comes from: six volume samples around it
/// (on the fly, any h), or one trilinear read of gradients precomputed at the voxels
/// (core::GradientVolume, h = 1 voxel; four bytes per voxel). Both are central differences;
/// they differ as interpolate-then-differentiate differs from differentiate-then-interpolate.
enum class Gradients { OnTheFly, Precomputed };
/// Which GPU stage marches the rays: the same GLSL and the same picture either way.
enum class Pipeline { Fragment, Compute };

/// Phong coefficients, applied with white light from a headlight. The defaults are VTK's
/// vtkVolumeProperty defaults, so side-by-side comparisons with VTK use the same lighting.
struct PhongMaterial {
    float ambient = 0.1f;
    float diffuse = 0.7f;
    float specular = 0.2f;
    float shininess = 10.0f;

    friend bool operator==(const PhongMaterial&, const PhongMaterial&) = default;
};

/// How the ray marcher renders a volume; shared by the GPU renderer and the CPU reference.
struct RenderSettings {
    RenderMode mode = RenderMode::DirectVolumeRendering;
    Compositing compositing = Compositing::FrontToBack;
    bool shading = true;  // Phong lighting from central-difference gradients (DVR and iso)
    PhongMaterial phong;
    float stepVoxels = 0.5f;          // sample distance, in voxels of the smallest spacing
    float gradientStepVoxels = 1.0f;  // h of the central differences, in voxels per axis
    bool jitter = false;              // offset each ray's first sample by a per-pixel fraction
    // Not a user's setting (never saved): which frame of an accumulation of jittered frames
    // this is, so that each frame moves every pixel's samples on (core::jitterFraction).
    unsigned jitterFrame = 0;
    bool emptySpaceSkipping = true;          // leap over bricks that cannot change the picture
    Pipeline pipeline = Pipeline::Fragment;  // GPU only; compute needs OpenGL 4.3
    // Precomputed: on llvmpipe a shaded frame of foot.raw takes half the time (850 -> 410 CPU
    // ms), for 4 bytes a voxel of memory. Used only where h is the texture's 1 voxel.
    Gradients gradients = Gradients::Precomputed;
    glm::vec3 background{0.0f};
    CropBox crop;    // what part of the volume's box is rendered
    ClipPlane clip;  // and on which side of a plane
    // The isosurface's value in data units (contracts section 5); none: the middle of the
    // volume's [min, max] (isoStoredValue).
    std::optional<float> isoValue;
    // DVR only: each sample's opacity times a factor of its gradient magnitude (data units per
    // mm); disabled by default, and then the renderers take their old path.
    GradientOpacity gradientOpacity;

    friend bool operator==(const RenderSettings&, const RenderSettings&) = default;
};

/// True for the modes that shade (DVR and the isosurface) when shading is on.
inline bool shades(const RenderSettings& settings) {
    return settings.shading && (settings.mode == RenderMode::DirectVolumeRendering ||
                                settings.mode == RenderMode::Isosurface);
}

/// True for DVR with gradient opacity enabled: its samples take gradients even unshaded.
inline bool appliesGradientOpacity(const RenderSettings& settings) {
    return settings.gradientOpacity.changesOpacity() &&
           settings.mode == RenderMode::DirectVolumeRendering;
}

/// True when a render with these settings reads gradients: to shade, or for gradient opacity.
inline bool takesGradients(const RenderSettings& settings) {
    return shades(settings) || appliesGradientOpacity(settings);
}

/// True when a render with these settings reads precomputed gradients (CPU and GPU alike).
inline bool readsPrecomputedGradients(const RenderSettings& settings) {
    return takesGradients(settings) && settings.gradients == Gradients::Precomputed &&
           settings.gradientStepVoxels == 1.0f;
}

/// The iso value in the volume's stored (raw) units, which the ray marchers compare samples
/// with: the settings' data value through the volume's DataUnits, or the middle of the
/// volume's stored [min, max] when the settings give none.
float isoStoredValue(const RenderSettings& settings, const Volume& volume);
/// The same from the volume's stored value range and units (what the GPU textures keep).
float isoStoredValue(const RenderSettings& settings, ValueRange stored, const DataUnits& units);
/// The same in data units: what the settings give, or the middle of [min, max] in data units.
float isoDataValue(const RenderSettings& settings, const Volume& volume);

}  // namespace voxscope::core
