#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "core/volume/volume.h"

namespace voxscope::core {

/// What one 3D texture may take on the GPU: at most maxSide voxels along each axis
/// (GL_MAX_3D_TEXTURE_SIZE) and, when the driver tells, at most maxBytes of memory (nullopt:
/// unknown, so only the sides are checked).
struct TextureBudget {
    int maxSide = 0;
    std::optional<std::uint64_t> maxBytes;
};

/// Voxels per axis after a box filter of these factors: ceil(dims / factors), so the far
/// blocks of a side that is not a multiple keep the voxels they have.
glm::ivec3 downsampledDims(glm::ivec3 dims, glm::ivec3 factors);

/// True when a volume of these dims and type fits the budget as it is.
bool fitsBudget(glm::ivec3 dims, VoxelType type, const TextureBudget& budget);

/// The smallest integer factors per axis that bring every side to at most maxSide; then, while
/// maxBytes is known and still exceeded, the factor of the axis with the most voxels left grows
/// by one (so the copy stays as close to isotropic in voxels as the original was). (1, 1, 1)
/// when the volume fits. The result may still not fit when no downsampling could (a budget of
/// less than one voxel): check with fitsBudget(downsampledDims(...)).
glm::ivec3 downsampleFactorsToFit(glm::ivec3 dims, VoxelType type, const TextureBudget& budget);

/// A copy of the volume reduced by a box filter: each voxel of the copy is the mean, rounded to
/// the nearest integer (halves up), of the factors.x x factors.y x factors.z block of voxels it
/// covers (a partial block at a far edge averages the voxels it has). Same voxel type. The
/// spacing grows by dims / downsampledDims per axis, so the physical extent (dims x spacing)
/// and with it the box in the scene stay the same. Preconditions: every factor >= 1.
/// progress, when given, is called before each z-slice of the copy with the fraction done so
/// far (0 first), and with 1 at the end; when it returns false before a slice the work stops
/// and LoadCancelled (core/base/progress.h) is thrown, as from a cancelled load.
using DownsampleProgress = std::function<bool(double fraction)>;
Volume downsample(const Volume& volume, glm::ivec3 factors,
                  const DownsampleProgress& progress = {});

/// "2x" when every axis has the same factor, else "2x2x1".
std::string formatFactors(glm::ivec3 factors);
/// "512x512x134".
std::string formatDims(glm::ivec3 dims);

}  // namespace voxscope::core
