// Any bytes as a raw volume file: loadRaw must load them or throw InputError, never crash, hang
// or allocate more than the file can justify (ASan's allocation limit catches that).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "core/base/input_error.h"
#include "core/io/raw_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // loadRaw reads a path; one scratch file per fuzzer process, rewritten for each input.
    static const std::string path = "/tmp/voxscope-fuzz-" + std::to_string(getpid()) + ".raw";
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) {
        return 0;
    }
    std::fwrite(data, 1, size, file);
    std::fclose(file);
    try {
        const auto volume = voxscope::core::loadRaw(path);
        (void)volume.valueRange();
    } catch (const voxscope::core::InputError&) {
    }
    return 0;
}
