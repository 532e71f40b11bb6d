#pragma once

// The readers of each format, for medical_reader.cpp (internal to voxscope_medical_io).
#include <filesystem>

#include "core/base/input_error.h"
#include "core/io/medical/medical_volume.h"

namespace voxscope::core::medical {

/// NRRD (.nrrd, .nhdr) and MetaImage (.mha, .mhd) through ITK's ImageIO classes.
MedicalVolume readItkFile(const std::filesystem::path& path, const std::string& format);
/// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through libnifti2 (ITK 5.2 reads no NIfTI-2).
MedicalVolume readNiftiFile(const std::filesystem::path& path);
/// A DICOM series through GDCM: path is a folder, or one file of the series.
MedicalVolume readDicomSeries(const std::filesystem::path& path, const MedicalReadOptions& options);
std::vector<SeriesSummary> findDicomSeries(const std::filesystem::path& path);

}  // namespace voxscope::core::medical
