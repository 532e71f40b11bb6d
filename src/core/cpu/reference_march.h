#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

#include "core/cpu/volume_scene.h"
#include "core/scene/camera.h"
#include "core/volume/volume_geometry.h"

// The CPU reference's per-ray functions (cpu_ray_marcher.cpp), for the queries along one ray
// (ray_queries.cpp) that must see the volume exactly as the reference draws it.
namespace voxscope::core::reference {

// Everything about one render that does not change from ray to ray, in the volume's local
// space (the box [-extent / 2, extent / 2], contracts section 1).
struct MarchContext {
    const Volume& volume;
    const TransferFunction& transferFunction;
    ValueDomain domain;
    RenderSettings settings;
    VolumeGeometry geometry;
    float stepLocal;  // the sample distance, in local units
    glm::mat4 localFromWorld;
    const BrickGrid* bricks;             // null: no empty-space skipping
    std::vector<std::uint8_t> occupied;  // per brick, for DVR (brickOccupancy)
    const GradientVolume* gradients;     // null: central differences on the fly
    float isoValue;                      // raw units (isoStoredValue)
    // Whether DVR applies settings.gradientOpacity; the factor's table position is the
    // gradient's length times gradientOpacityEntries (gradientOpacityEntriesPerRendererGradient).
    bool gradientOpacity;
    float gradientOpacityEntries;
};

MarchContext makeContext(const VolumeScene& scene, const RenderSettings& settings);

/// The ray (local space) against the box, cropped and clipped: where it enters and leaves.
glm::vec2 intersectBox(const Ray& ray, const MarchContext& context);
/// The raw value at a local position, trilinear, as the GPU's 3D texture returns it.
float sampleVolume(const MarchContext& context, glm::vec3 local);
/// The transfer function's colour and opacity (not premultiplied) of a raw value.
glm::vec4 classify(const MarchContext& context, float value);
/// A DVR sample's colour (shaded if asked) and step-corrected opacity.
glm::vec4 sampleColour(const MarchContext& context, glm::vec3 local, glm::vec3 direction);
/// The raw value a projection draws for the ray over span (which holds at least one sample):
/// its samples' largest (MIP), smallest (MinIP) or mean (average), every sample read.
float projectedValue(const MarchContext& context, const Ray& ray, glm::vec2 span, float offset);
/// Minimum or average intensity projection of the ray over span, premultiplied.
glm::vec4 marchProjection(const MarchContext& context, const Ray& ray, glm::vec2 span,
                          float offset);
/// The ray parameter of the first crossing of the iso value, if any.
std::optional<float> isoCrossing(const MarchContext& context, const Ray& ray, glm::vec2 span,
                                 float offset);

}  // namespace voxscope::core::reference
