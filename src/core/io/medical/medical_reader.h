#pragma once

// The medical file readers (NRRD, MetaImage, NIfTI-1 and -2, DICOM series) behind one function.
// This header, like everything outside this folder's .cpp files, includes no ITK, GDCM or NIfTI
// header: their headers are heavy and stay inside the voxscope_medical_io library.
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/medical/medical_volume.h"

namespace voxscope::core {

/// "nrrd", "metaimage", "nifti" or "dicom" for a path these readers take (by extension, a
/// folder, or the DICM mark of a DICOM file); empty for anything else (a raw file).
std::string medicalFormatOf(const std::filesystem::path& path);

/// Reads the volume at path (its format by medicalFormatOf). Throws InputError with one line
/// naming the file, what was expected and what was found, before allocating more than the
/// file can hold.
MedicalVolume readMedicalVolume(const std::filesystem::path& path,
                                const MedicalReadOptions& options = {});

/// The DICOM series in a folder (or beside a file), most images first, from their headers
/// alone (for a chooser before anything is read). Throws InputError for a folder it cannot
/// list or one without DICOM images.
std::vector<SeriesSummary> findDicomSeries(const std::filesystem::path& path);

}  // namespace voxscope::core
