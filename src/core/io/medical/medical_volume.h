#pragma once

// What the medical readers return: a Volume and what its file says beyond it.
#include <string>
#include <vector>

#include "core/io/raw_loader.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// One stack of a DICOM series found beside the file or in the folder opened: the images of one
/// SeriesInstanceUID that share an orientation and a grid (contracts section 6).
struct SeriesSummary {
    std::string uid;
    int stack = 0;  // within the series; 0 holds the most images
    std::string description;
    std::string modality;
    std::string orientation;  // "axial", "coronal", "sagittal" or "oblique"
    int images = 0;
    int columns = 0;  // the first image's size, pixels
    int rows = 0;

    /// What --series takes to open this stack: "UID" for stack 0 (as scenes saved before stacks
    /// name it), else "UID:stack".
    std::string selector() const { return stack == 0 ? uid : uid + ":" + std::to_string(stack); }
};

/// What a medical file says beyond its Volume, for `info` (contracts section 5).
struct MedicalFileFacts {
    std::string format;                 // "nrrd", "metaimage", "nifti" or "dicom"
    std::string voxelType;              // the file's voxel type: "uint8", "int16", "float32"...
    std::string precision;              // empty when stored values map exactly onto the file's
    std::vector<std::string> notes;     // what was left out, e.g. the later volumes of a 4D file
    std::vector<SeriesSummary> series;  // DICOM: every stack found, most images first
};

struct MedicalVolume {
    Volume volume;  // with its DataUnits and PatientPlacement set
    MedicalFileFacts facts;
};

struct MedicalReadOptions {
    /// DICOM: "UID" (that series' largest stack) or "UID:stack"; empty: a named file's own stack,
    /// a folder's stack with the most images.
    std::string seriesUid;
    /// Told the fraction read: a DICOM series after each image file, other formats once at the
    /// end (their libraries read in one call). When it returns false the read stops and throws
    /// LoadCancelled.
    LoadProgress progress;
};

}  // namespace voxscope::core
