#pragma once

// A folder's DICOM images split into stacks (contracts section 6): by SeriesInstanceUID, then by
// grid and orientation, then into slabs along the slice normal, so that a localiser or a slab
// elsewhere inside a series is a stack of its own. No GDCM here: the rules are tested alone.
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/io/medical/dicom_series.h"
#include "core/io/medical/medical_volume.h"

namespace voxscope::core::medical {

struct DicomStack {
    SeriesSummary summary;
    std::vector<DicomSlice> slices;  // in scan order; stackSlices orders them
};

/// Every stack of the images given, most images first (a series' stacks numbered from 0 in that
/// order). Images of one series, grid and orientation form one stack unless a gap along their
/// normal is more than kSlabGap times their median gap: there a new slab starts. A smaller
/// gap (a missing slice) stays in the stack, for stackSlices to refuse.
std::vector<DicomStack> splitIntoStacks(std::vector<DicomSlice> slices);
constexpr double kSlabGap = 2.5;

/// "axial", "coronal" or "sagittal" where the slice normal lies within 30 degrees of the
/// patient's S, P or L axis, else "oblique".
std::string_view orientationName(const DicomSlice& slice);

/// The stack to read: the one selector names ("UID" for that series' stack 0, or "UID:stack"),
/// else the one holding namedFile (empty when a folder was opened), else the first (most
/// images).
const DicomStack& chosenStack(const std::vector<DicomStack>& stacks, std::string_view selector,
                              const std::filesystem::path& namedFile, const InputErrorSource& err);

}  // namespace voxscope::core::medical
