#pragma once

#include <string>
#include <string_view>

#include "core/io/medical/medical_reader.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// Opens what a user names on the command line or in a scene file:
///   "phantom:shepp-logan[:N]", "phantom:shepp-logan-modified[:N]", "phantom:marschner-lobb[:N]"
///   (N voxels per side, 2..512; defaults 128 and 41); a medical file or DICOM folder
///   (.nrrd/.nhdr, .mha/.mhd, .nii/.nii.gz, .dcm or a file marked DICM, a folder: contracts
///   section 5); or else the path of a raw volume file.
/// seriesUid picks a DICOM series (contracts section 5's --series); empty: the one with the most
/// images. Throws InputError for an unknown phantom, a bad size, a file its reader refuses, or
/// a series named for a source that is not DICOM.
/// progress: as loadRaw's (a DICOM series reports after each file; the other medical formats
/// and the phantoms once at the end).
Volume openVolume(std::string_view source, std::string_view seriesUid = {},
                  const LoadProgress& progress = {});

/// A volume with what its source says about it beyond the Volume (for `info`).
struct OpenedVolume {
    Volume volume;
    MedicalFileFacts facts;  // for raw files and phantoms: format and voxel type only
};
OpenedVolume openVolumeWithFacts(std::string_view source, std::string_view seriesUid = {},
                                 const LoadProgress& progress = {});

/// "phantom" for the built-in phantoms; "nrrd", "metaimage", "nifti" or "dicom" for medical
/// files and folders; "raw" for other files.
std::string volumeSourceFormat(std::string_view source);

}  // namespace voxscope::core
