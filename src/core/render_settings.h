#pragma once

#include <glm/vec3.hpp>

namespace voxscope::core {

enum class RenderMode { DirectVolumeRendering, MaximumIntensityProjection };
enum class Compositing { FrontToBack, BackToFront };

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
    bool shading = true;  // Phong lighting from central-difference gradients (DVR only)
    PhongMaterial phong;
    float stepVoxels = 0.5f;          // sample distance, in voxels of the smallest spacing
    float gradientStepVoxels = 1.0f;  // h of the central differences, in voxels per axis
    bool jitter = false;              // offset each ray's first sample by a per-pixel fraction
    bool emptySpaceSkipping = true;   // leap over bricks that cannot change the picture
    glm::vec3 background{0.0f};

    friend bool operator==(const RenderSettings&, const RenderSettings&) = default;
};

}  // namespace voxscope::core
