#pragma once

#include <glm/mat3x3.hpp>

#include "core/scene/transform.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// World axes of a volume with patient geometry (contracts section 5): world = (x, z, -y) of
/// LPS, so +X is the patient's Left, +Y Superior, +Z Anterior (azimuth 0 sees the face).
glm::dmat3 worldFromLps();

/// The volume node's transform for such a volume: its voxel axes (node-local x, y, z) turned to
/// the direction matrix's patient directions in world axes, centred (no translation), the box's
/// extent (longest side 1) unchanged. A left-handed direction matrix (one axis flipped) cannot
/// be a rotation: it becomes a rotation and a mirror of local x (scale.x = -1). Volumes without
/// patient geometry (raw files, phantoms) keep section 1's placement: the identity.
/// Where volume nodes are made: the UI's scene document (a freshly opened volume), and the
/// CLI's render and bench.
Transform patientNodeTransform(const Volume& volume);

}  // namespace voxscope::core
