// Any text as a scene file: parseScene must load it or throw InputError, and what it loads must
// write back out and read again.
#include <cstdint>
#include <string_view>

#include "core/base/input_error.h"
#include "core/io/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto document = voxscope::core::parseScene(text, "fuzz.scene.json");
        const auto again =
            voxscope::core::parseScene(voxscope::core::formatScene(document), "again");
        if (again.scene.size() != document.scene.size()) {
            __builtin_trap();
        }
    } catch (const voxscope::core::InputError&) {
    }
    return 0;
}
