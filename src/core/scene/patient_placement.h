#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <string>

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

/// The patient directions a world direction points to, as the letters at a 2D view's edges
/// show them: L/R for world +-X, S/I for +-Y, A/P for +-Z (section 5's world axes), the
/// largest component first, and only components of at least a quarter of the direction's
/// length (so an axis-aligned view says "L", one turned 30 degrees "LA"). Empty for zero.
std::string patientDirectionLetters(glm::vec3 worldDirection);

}  // namespace voxscope::core
