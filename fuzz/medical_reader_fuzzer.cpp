// Any bytes as a medical file of one format (FUZZ_FORMAT_EXTENSION, set per target by
// fuzz/CMakeLists.txt: .nrrd, .mha, .nii, .dcm): readMedicalVolume must read them or throw
// InputError, never crash, hang or allocate more than the file can justify (ASan's allocation
// limit catches that). Known limit: Debian's GDCM is built with assertions on, and an assert
// inside GDCM's parser aborts the process; such a finding is GDCM's, reported upstream, not
// a bug of ours unless our checks could have refused the file first.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/base/input_error.h"
#include "core/io/medical/medical_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // One folder per fuzzer process holding only this file: a DICOM file opens its folder.
    static const std::filesystem::path folder = [] {
        const auto path = std::filesystem::temp_directory_path() /
                          ("voxscope-fuzz-medical-" + std::to_string(getpid()));
        std::filesystem::create_directories(path);
        return path;
    }();
    static const std::string path = (folder / ("input" FUZZ_FORMAT_EXTENSION)).string();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) {
        return 0;
    }
    std::fwrite(data, 1, size, file);
    std::fclose(file);
    try {
        const auto read = voxscope::core::readMedicalVolume(path);
        (void)read.volume.valueRange();
    } catch (const voxscope::core::InputError&) {
    }
    return 0;
}
