#pragma once

// The medical file readers (NRRD, MetaImage, NIfTI-1 and -2, DICOM series) behind one function.
// This header, like everything outside this folder's .cpp files, includes no ITK, GDCM or NIfTI
// header: their headers are heavy and stay inside the voxscope_medical_io library.
#include <filesystem>
#include <string>
#include <vector>

#include "core/volume/volume.h"

namespace voxscope::core {

/// One DICOM series found beside the file or in the folder opened.
struct SeriesSummary {
    std::string uid;
    std::string description;
    std::string modality;
    int images = 0;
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
};

/// "nrrd", "metaimage", "nifti" or "dicom" for a path these readers take (by extension, a
/// folder, or the DICM mark of a DICOM file); empty for anything else (a raw file).
std::string medicalFormatOf(const std::filesystem::path& path);

/// Reads the volume at path (its format by medicalFormatOf). Throws InputError with one line
/// naming the file, what was expected and what was found, before allocating more than the
/// file can hold.
MedicalVolume readMedicalVolume(const std::filesystem::path& path,
                                const MedicalReadOptions& options = {});

}  // namespace voxscope::core
