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
    glm::dvec2 pixelSpacing{1.0};       // between columns (x), between rows (y), mm
    double spacingBetweenSlices = 0.0;  // mm; 0 where the header has none
    double sliceThickness = 0.0;        // mm; 0 where the header has none
    /// A multi-frame image's frame positions (ImagePositionPatient of each frame, mm LPS, in
    /// file order) where its header gives them: Enhanced CT/MR per-frame groups, RT Dose
    /// GridFrameOffsetVector, NM SpacingBetweenSlices; empty otherwise.
    std::vector<glm::dvec3> framePositions;
    std::string description;  // SeriesDescription
    std::string modality;
};

/// The slices of one series in patient order and the grid they make.
struct SliceStack {
    std::vector<DicomSlice> slices;  // sorted along the slice normal, lowest first
    PatientPlacement placement;
    glm::dvec3 spacing{1.0};
};

/// The unit normal of an image's plane: row direction x column direction.
glm::dvec3 sliceNormal(const DicomSlice& slice);

/// Whether two images' rows and columns run the same way (to the cosines' print precision).
bool sameOrientation(const DicomSlice& a, const DicomSlice& b);

/// Sorts one series' slices by ImagePositionPatient projected on the slice normal (never by file
/// name or InstanceNumber) and derives the grid; a single image is as thick as its
/// SpacingBetweenSlices, else its SliceThickness, else 1 mm; one multi-frame image with frame
/// positions is stacked by them, first frame first. Refuses, naming the folder: images of
/// different sizes or orientations, two images at one position, uneven gaps (a missing slice: not
/// resampled), and gantry tilt (slices shifted within their plane: not resampled).
SliceStack stackSlices(std::vector<DicomSlice> slices, const InputErrorSource& err);

}  // namespace voxscope::core::medical
