#pragma once

#include <glm/vec3.hpp>

#include "core/volume/volume.h"

namespace voxscope::core {

/// The numbers both ray marchers (GPU and CPU) derive from a volume's grid, in the node's local
/// space, where the box is [-extent / 2, extent / 2] (contracts section 1).
struct VolumeGeometry {
    glm::vec3 extent;                // the normalized extent: longest side 1
    glm::vec3 dims;                  // voxels per axis
    glm::vec3 spacingInMinSpacings;  // spacing / smallest spacing: 1 on the finest axis
    float voxelLocal;                // one voxel of the smallest spacing, in local units
    float minSpacing;                // the smallest spacing, mm: the gradients' unit length

    explicit VolumeGeometry(const Volume& volume);

    /// A voxel coordinate (voxel i's centre at i) as a local position: the inverse of the
    /// ray marchers' local / extent + 0.5 = (voxel + 0.5) / dims.
    glm::vec3 localFromVoxel(glm::vec3 voxel) const {
        return ((voxel + 0.5f) / dims - 0.5f) * extent;
    }
};

}  // namespace voxscope::core
