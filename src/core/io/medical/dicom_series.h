#pragma once

// A DICOM series as its headers describe it, before any pixel is read: which files, in which
// order, on which grid. No GDCM here, so the ordering and spacing rules are tested on their own.
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/volume/patient_space.h"

namespace voxscope::core::medical {

/// One image file's header facts (from GDCM's scanner).
struct DicomSlice {
    std::string file;
    std::string seriesUid;
    glm::dvec3 position{0.0};  // ImagePositionPatient, mm LPS
    bool hasPosition = false;
    glm::dvec3 rowDirection{1.0, 0.0, 0.0};  // ImageOrientationPatient, first three
    glm::dvec3 columnDirection{0.0, 1.0, 0.0};
    int rows = 0;
    int columns = 0;
    glm::dvec2 pixelSpacing{1.0};  // between columns (x), between rows (y), mm
};

/// The slices of one series in patient order and the grid they make.
struct SliceStack {
    std::vector<DicomSlice> slices;  // sorted along the slice normal, lowest first
    PatientPlacement placement;
    glm::dvec3 spacing{1.0};
};

/// Sorts one series' slices by ImagePositionPatient projected on the slice normal (never by file
/// name or InstanceNumber) and derives the grid. Refuses, naming the folder: images of different
/// sizes or orientations, two images at one position, uneven gaps (a missing slice: not
/// resampled), and gantry tilt (slices shifted within their plane: not resampled).
SliceStack stackSlices(std::vector<DicomSlice> slices, const InputErrorSource& err);

}  // namespace voxscope::core::medical
