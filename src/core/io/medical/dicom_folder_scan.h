#pragma once

// Finding DICOM images and reading their headers (through DCMTK, stopping before the pixel
// data): what the stack chooser and the series reader start from.
#include <filesystem>
#include <vector>

#include "core/io/medical/dicom_stacks.h"

namespace voxscope::core::medical {

/// Every stack of the DICOM images at path: a folder is searched recursively (a DICOMDIR is
/// not needed, and not parsed: the search finds every file it names); a named file's header is
/// read first, and the file refused at once when it holds no image, then its folder's. Refuses
/// a folder without DICOM images.
std::vector<DicomStack> scanDicomStacks(const std::filesystem::path& path,
                                        const InputErrorSource& err);

}  // namespace voxscope::core::medical
