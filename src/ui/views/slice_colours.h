#pragma once

#include <QColor>
#include <cmath>
#include <glm/vec3.hpp>

namespace voxscope::ui {

/// The colour of the slice plane facing a patient direction, as 3D Slicer colours its views:
/// axial (facing S) red, coronal (facing P) green, sagittal (facing L) yellow; the voxel
/// planes of a raw volume take the colour of the patient plane they stand for.
inline QColor sliceColour(glm::dvec3 normal) {
    const glm::dvec3 size(std::abs(normal.x), std::abs(normal.y), std::abs(normal.z));
    if (size.z >= size.x && size.z >= size.y) {
        return {243, 74, 51};  // axial
    }
    return size.y >= size.x ? QColor(110, 176, 75) : QColor(237, 213, 76);  // coronal, sagittal
}

}  // namespace voxscope::ui
