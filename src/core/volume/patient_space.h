#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace voxscope::core {

/// The file's units for a stored voxel value (contracts section 5): value = offset + scale *
/// stored. Hounsfield units for CT after DICOM's rescale. The default is the identity, what raw
/// files and phantoms have.
struct DataUnits {
    double offset = 0.0;
    double scale = 1.0;

    double value(double stored) const { return offset + scale * stored; }
    bool operator==(const DataUnits&) const = default;
};

/// Where a voxel grid lies in patient space, as ITK reports it: LPS coordinates in mm (x to
/// the patient's Left, y to Posterior, z to Superior). Voxel (i, j, k) is at
/// origin + axes * (spacing * (i, j, k)).
struct PatientPlacement {
    glm::dvec3 origin{0.0};  // the centre of voxel (0, 0, 0), mm
    glm::dmat3 axes{1.0};    // column c: the unit LPS direction of voxel axis c (i, j, k)
};

}  // namespace voxscope::core
