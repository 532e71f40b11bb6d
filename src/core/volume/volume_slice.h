#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "core/volume/histogram.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// The planes a slice can lie in (contracts section 5's `voxscope slice --axis`): the patient
/// planes, resampled in the radiological convention of 3D Slicer's views, and the voxel planes
/// as stored (i: a plane of constant i, and so on).
enum class SliceAxis { Axial, Coronal, Sagittal, I, J, K };
/// "axial", "coronal", "sagittal", "i", "j", "k", in SliceAxis's order.
const char* sliceAxisName(SliceAxis axis);
std::optional<SliceAxis> sliceAxisNamed(std::string_view name);

/// A slice's pixel grid in patient space (LPS, mm): pixel (c, r)'s centre is at
/// origin + c * column + r * row, row 0 at the top of the image.
///
/// Patient planes: axial has the patient's Left to the image right and Posterior down
/// (anterior up, the patient's right on the image left); coronal Left to the right and Inferior
/// down; sagittal Posterior to the right (anterior on the left) and Inferior down. Their pixels
/// are the smallest voxel spacing apart and cover the volume's voxel centres seen along the
/// normal; slices are `step` mm apart along the normal (the spacing of the voxel axis nearest
/// to it), slice 0 at the lowest of them. Voxel planes: one pixel per voxel, the first voxel
/// axis of the plane across (i for k and j, j for i), the second down.
struct SlicePlane {
    glm::dvec3 origin{0.0};
    glm::dvec3 column{1.0, 0.0, 0.0};
    glm::dvec3 row{0.0, 1.0, 0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // unit; slice positions grow along it
    int width = 1;
    int height = 1;
    int index = 0;          // which slice
    int count = 1;          // of how many
    double position = 0.0;  // mm along the normal (normal . a point of the plane)
    double step = 1.0;      // mm between slices
};

/// Which slice: by index (0 .. count - 1), by position in mm along the plane's normal (LPS:
/// z for axial, y for coronal, x for sagittal; the nearest slice's index is reported), or the
/// middle one. `size`: the image's pixels, the grid scaled to fit and centred (letterboxed);
/// none: the natural size. Throws InputError for an index or position outside the volume.
struct SliceChoice {
    std::optional<int> index;
    std::optional<double> positionMm;
    std::optional<glm::ivec2> size;
};
SlicePlane slicePlane(const Volume& volume, SliceAxis axis, const SliceChoice& choice = {});

/// The slice of `axis` nearest to a patient point (LPS, mm): the point's position along the
/// normal, clamped to the volume's slices and snapped to the nearest one.
SlicePlane slicePlaneThrough(const Volume& volume, SliceAxis axis, glm::dvec3 patient);
/// The slice at a position in mm along the normal, clamped and snapped the same way (a view's
/// saved position, which may come from a scene file of another volume); none: the middle.
SlicePlane slicePlaneAt(const Volume& volume, SliceAxis axis, std::optional<double> positionMm);

/// A voxel coordinate (voxel centres at whole numbers) in patient mm, and back: the volume's
/// own placement, or, for raw files and phantoms, voxel axes along L, P, S from 0.
glm::dvec3 patientAtVoxel(const Volume& volume, glm::dvec3 voxel);
glm::dvec3 voxelAtPatient(const Volume& volume, glm::dvec3 patient);
/// A voxel coordinate in the volume node's local space, where the box is
/// [-extent / 2, extent / 2] (contracts section 1), and back.
glm::dvec3 localAtVoxel(const Volume& volume, glm::dvec3 voxel);
glm::dvec3 voxelAtLocal(const Volume& volume, glm::dvec3 local);

/// A pixel position (centres at whole numbers) of the slice in patient mm, and the pixel
/// position of a patient point projected onto the plane.
glm::dvec3 patientAtPixel(const SlicePlane& plane, glm::dvec2 pixel);
glm::dvec2 pixelAtPatient(const SlicePlane& plane, glm::dvec3 patient);

/// The stored value at every pixel centre, x fastest, trilinear with the volume's own clamping
/// within half a voxel of its border, NaN outside it.
std::vector<float> sampleSlice(const Volume& volume, const SlicePlane& plane);

/// Window and level in data units (contracts section 5): grey = clamp((v - (L - W / 2)) / W).
struct WindowLevel {
    double width = 1.0;
    double level = 0.5;
    bool operator==(const WindowLevel&) const = default;
};
/// The window covering the volume's [min, max] in data units.
WindowLevel defaultWindowLevel(const Volume& volume);
/// The window the application's slice views start with: from the histogram bin below which
/// kRobustLowFraction of the voxels lie to the one kRobustHighFraction reach, so that a few
/// extreme voxels (an MR's bright outliers, metal in a CT) do not leave the slices dark, as
/// Slicer's automatic window does; the volume's [min, max] for an empty histogram or where
/// the two bins meet.
inline constexpr double kRobustLowFraction = 0.005;
inline constexpr double kRobustHighFraction = 0.995;
WindowLevel robustWindowLevel(const Volume& volume, const Histogram& histogram);

}  // namespace voxscope::core
