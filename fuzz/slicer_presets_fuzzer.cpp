// Any text as a 3D Slicer presets.xml: parseSlicerPresets must accept it or throw InputError, and
// whatever it accepts must sample to a valid table over any domain.
#include <cstdint>
#include <string_view>

#include "core/base/input_error.h"
#include "core/io/slicer_presets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto presets = voxscope::core::parseSlicerPresets(text, "fuzz.xml");
        for (const auto& preset : presets) {
            const auto function = voxscope::core::sampleSlicerPreset(
                preset, {-1024.0f, 3071.0f}, voxscope::core::DataUnits{-1024.0, 1.0});
            for (const auto& entry : function.entries()) {
                for (int c = 0; c < 4; ++c) {
                    if (!(entry[c] >= 0.0f && entry[c] <= 1.0f)) {
                        __builtin_trap();
                    }
                }
            }
        }
    } catch (const voxscope::core::InputError&) {
    }
    return 0;
}
