// Any bytes as a medical file of one format (FUZZ_FORMAT_EXTENSION, set per target by
// fuzz/CMakeLists.txt: .nrrd, .mha, .nii, .dcm): the reader must read them or throw InputError,
// never crash, hang or allocate more than the file can justify (ASan's allocation limit catches
// that).
//
// With FUZZ_ISOLATED (the DICOM target) the file goes through readMedicalVolumeIsolated, as the
// application and the CLI read it: Debian's GDCM keeps its assertions, and an input that makes
// it abort is a refusal (the child dies, this process lives), not a finding. A sanitizer report
// in the child is one: the child's sanitizers exit with kSanitizerExit, and that stops this
// process too. Coverage guidance comes from this process only (the child's counters stay in the
// child), so for the child's code this is closer to random testing of mutated seeds.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/base/input_error.h"
#include "core/io/isolated_reader.h"
#include "core/io/medical/medical_reader.h"

namespace {

constexpr int kSanitizerExit = 86;

voxscope::core::MedicalVolume readInput(const std::string& path) {
#ifdef FUZZ_ISOLATED
    return voxscope::core::readMedicalVolumeIsolated(path);
#else
    return voxscope::core::readMedicalVolume(path);
#endif
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // Read by the sanitizers of every child started from here (this process's own are set).
    const std::string exit = "exitcode=" + std::to_string(kSanitizerExit);
    setenv("ASAN_OPTIONS", exit.c_str(), 1);
    setenv("UBSAN_OPTIONS", (exit + ":print_stacktrace=1").c_str(), 1);
    return 0;
}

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
        const auto read = readInput(path);
        (void)read.volume.valueRange();
    } catch (const voxscope::core::ReaderStopped& stopped) {
        if (stopped.exit().signal == 0 && stopped.exit().status == kSanitizerExit) {
            std::fprintf(stderr, "the reader's sanitizers reported: %s\n", stopped.what());
            std::abort();
        }
    } catch (const voxscope::core::InputError&) {
    }
    return 0;
}
