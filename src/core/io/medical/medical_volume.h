#pragma once

// What the medical readers return: a Volume and what its file says beyond it.
#include <string>
#include <vector>

#include "core/io/raw_loader.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// One DICOM series found beside the file or in the folder opened.
struct SeriesSummary {
    std::string uid;
    std::string description;
    std::string modality;
    int images = 0;
    int columns = 0;  // the first image's size, pixels
    int rows = 0;
};

/// What a medical file says beyond its Volume, for `info` (contracts section 5).
struct MedicalFileFacts {
    std::string format;                 // "nrrd", "metaimage", "nifti" or "dicom"
    std::string voxelType;              // the file's voxel type: "uint8", "int16", "float32"...
    std::string precision;              // empty when stored values map exactly onto the file's
    std::vector<std::string> notes;     // what was left out, e.g. the later volumes of a 4D file
    std::vector<SeriesSummary> series;  // DICOM: every series found, most images first
};

struct MedicalVolume {
    Volume volume;  // with its DataUnits and PatientPlacement set
    MedicalFileFacts facts;
};

struct MedicalReadOptions {
    std::string seriesUid;  // DICOM: the series to read; empty: the one with the most images
    /// Told the fraction read: a DICOM series after each image file, other formats once at the
    /// end (their libraries read in one call). When it returns false the read stops and throws
    /// LoadCancelled.
    LoadProgress progress;
};

}  // namespace voxscope::core
