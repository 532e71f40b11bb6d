#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace voxscope::core {

/// What a file is when its first bytes (or, for Analyze, its name and size) show a format
/// Voxscope does not read, in words for the user: "an HDF5 file (MINC 2, Imaris, BigDataViewer
/// and others store volumes in HDF5)", "a gzip-compressed file", ... ; none for anything else,
/// the raw files among them (their first line is text: "X Y Z"). Reads at most 348 bytes.
std::optional<std::string> foreignFormatOf(const std::filesystem::path& path);

/// The formats Voxscope does read, for a message that refuses another.
inline constexpr const char* kReadFormats =
    "raw volumes ('X Y Z' and spacing lines, then the voxels), NRRD (.nrrd, .nhdr), MetaImage "
    "(.mha, .mhd), NIfTI (.nii, .nii.gz) and DICOM files or folders";

}  // namespace voxscope::core
