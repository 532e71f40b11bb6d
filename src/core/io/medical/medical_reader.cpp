#include "core/io/medical/medical_reader.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "core/io/medical/format_readers.h"

namespace voxscope::core {

namespace {

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

// A DICOM Part 10 file: 128 bytes of preamble, then "DICM".
bool hasDicomMark(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char mark[132] = {};
    in.read(mark, sizeof mark);
    return in.gcount() == sizeof mark && std::string_view(mark + 128, 4) == "DICM";
}

}  // namespace

std::string medicalFormatOf(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        return "dicom";
    }
    const std::string name = lowerCase(path.filename().string());
    const auto endsWith = [&](std::string_view suffix) { return name.ends_with(suffix); };
    if (endsWith(".nrrd") || endsWith(".nhdr")) {
        return "nrrd";
    }
    if (endsWith(".mha") || endsWith(".mhd")) {
        return "metaimage";
    }
    if (endsWith(".nii") || endsWith(".nii.gz")) {
        return "nifti";
    }
    if (endsWith(".dcm") || endsWith(".dicom") || endsWith(".ima") || hasDicomMark(path)) {
        return "dicom";
    }
    return {};
}

MedicalVolume readMedicalVolume(const std::filesystem::path& path,
                                const MedicalReadOptions& options) {
    const std::string format = medicalFormatOf(path);
    if (format == "dicom") {
        return medical::readDicomSeries(path, options);
    }
    if (format != "nifti" && format != "nrrd" && format != "metaimage") {
        InputErrorSource(path.string())
            .fail("", "a .nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz or DICOM file or folder",
                  "another kind of file");
    }
    MedicalVolume read =
        format == "nifti" ? medical::readNiftiFile(path) : medical::readItkFile(path, format);
    if (options.progress && !options.progress(1.0)) {
        throw LoadCancelled();
    }
    return read;
}

std::vector<SeriesSummary> findDicomSeries(const std::filesystem::path& path) {
    return medical::findDicomSeries(path);
}

}  // namespace voxscope::core
