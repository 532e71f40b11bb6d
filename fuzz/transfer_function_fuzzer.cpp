// Any text as a ParaView preset: parseTransferFunction must accept it or throw InputError.
#include <cstdint>
#include <string_view>

#include "core/base/input_error.h"
#include "core/io/transfer_function_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto loaded = voxscope::core::parseTransferFunction(text, "fuzz.json");
        // Whatever loads must be a valid table: every component in [0, 1].
        for (const auto& entry : loaded.function.entries()) {
            for (int c = 0; c < 4; ++c) {
                if (!(entry[c] >= 0.0f && entry[c] <= 1.0f)) {
                    __builtin_trap();
                }
            }
        }
    } catch (const voxscope::core::InputError&) {
    }
    return 0;
}
