#include "core/volume/volume_geometry.h"

#include <algorithm>

namespace voxscope::core {

VolumeGeometry::VolumeGeometry(const Volume& volume)
    : extent(volume.normalizedExtent()), dims(volume.dims()) {
    const glm::vec3 spacing = volume.spacing();
    minSpacing = std::min({spacing.x, spacing.y, spacing.z});
    const glm::vec3 physical = dims * spacing;
    spacingInMinSpacings = spacing / minSpacing;
    voxelLocal = minSpacing / std::max({physical.x, physical.y, physical.z});
}

}  // namespace voxscope::core
