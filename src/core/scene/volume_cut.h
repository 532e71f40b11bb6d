#pragma once

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>

#include "core/scene/camera.h"

namespace voxscope::core {

/// The part of the volume kept, as fractions (0..1) of its box along each voxel axis (contracts
/// section 5's --crop x0,x1,y0,y1,z0,z1): VTK's cropping region, Slicer's ROI.
struct CropBox {
    glm::vec3 low{0.0f};
    glm::vec3 high{1.0f};

    /// Every low below its high, all within [0, 1].
    bool isValid() const;
    friend bool operator==(const CropBox&, const CropBox&) = default;
};

/// A clip plane in node-local coordinates (section 1's box, so it moves with the volume): what
/// is kept is the half-space normal . p >= distance (section 5's --clip nx,ny,nz,d).
struct ClipPlane {
    bool enabled = false;
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    float distance = 0.0f;

    /// The other half-space.
    ClipPlane flipped() const { return {enabled, -normal, -distance}; }
    friend bool operator==(const ClipPlane&, const ClipPlane&) = default;
};

/// The crop box in node-local coordinates, for a box of this extent centred on the origin:
/// (low corner, high corner).
struct LocalBox {
    glm::vec3 low;
    glm::vec3 high;
};
inline LocalBox croppedBox(glm::vec3 extent, const CropBox& crop) {
    return {(crop.low - 0.5f) * extent, (crop.high - 0.5f) * extent};
}

/// The crop box's six faces, numbered 2 axis + end (end 0 the low face, 1 the high face): what
/// a handle in a view drags.
inline constexpr int kCropFaces = 6;
/// The centre of a face in node-local coordinates, for a box of this extent.
glm::vec3 cropFaceCentre(glm::vec3 extent, const CropBox& crop, int face);
/// The crop with one face moved to `fraction` of the box along its axis, held within [0, 1]
/// and at least kMinCropWidth from the opposite face (a drag past it stops there).
CropBox movedCropFace(const CropBox& crop, int face, float fraction);
inline constexpr float kMinCropWidth = 0.01f;

/// The point of the clip plane nearest the node's origin (the box's centre): where its handle
/// sits. Moving it by t along normal / |normal|^2 changes the distance by t.
glm::vec3 clipPlaneAnchor(const ClipPlane& clip);

/// Where a ray in node-local coordinates enters and leaves what is rendered: the box of this
/// extent, cropped, and on the kept side of the clip plane. Entry >= exit: nothing on the ray.
/// Every renderer marches this span (the GLSL's cutSpan in ray_march.glsl is the same
/// arithmetic), so a cut face is where the first sample is taken from, jitter or not.
inline glm::vec2 cutSpan(const Ray& ray, glm::vec3 extent, const CropBox& crop,
                         const ClipPlane& clip) {
    const LocalBox box = croppedBox(extent, crop);
    glm::vec2 span = intersectSlabs(ray, box.low, box.high);
    if (!clip.enabled) {
        return span;
    }
    // normal . (origin + t direction) >= distance
    const float along = glm::dot(clip.normal, ray.direction);
    const float margin = glm::dot(clip.normal, ray.origin) - clip.distance;
    if (along > 0.0f) {
        span.x = std::max(span.x, -margin / along);
    } else if (along < 0.0f) {
        span.y = std::min(span.y, -margin / along);
    } else if (margin < 0.0f) {
        span.y = -std::numeric_limits<float>::infinity();  // parallel, on the cut side
    }
    return span;
}

}  // namespace voxscope::core
