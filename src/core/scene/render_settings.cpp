#include "core/scene/render_settings.h"

#include <array>

#include "core/volume/volume.h"

namespace voxscope::core {

namespace {

constexpr std::array<const char*, 5> kModeNames{"dvr", "mip", "minip", "average", "iso"};

}  // namespace

const char* renderModeName(RenderMode mode) { return kModeNames[std::size_t(mode)]; }

std::optional<RenderMode> renderModeNamed(std::string_view name) {
    for (std::size_t i = 0; i < kModeNames.size(); ++i) {
        if (name == kModeNames[i]) {
            return RenderMode(i);
        }
    }
    return std::nullopt;
}

float isoStoredValue(const RenderSettings& settings, ValueRange stored, const DataUnits& units) {
    if (!settings.isoValue) {
        return 0.5f * (float(stored.min) + float(stored.max));
    }
    return float((double(*settings.isoValue) - units.offset) / units.scale);
}

float isoStoredValue(const RenderSettings& settings, const Volume& volume) {
    return isoStoredValue(settings, volume.valueRange(), volume.units());
}

float isoDataValue(const RenderSettings& settings, const Volume& volume) {
    return float(volume.units().value(double(isoStoredValue(settings, volume))));
}

}  // namespace voxscope::core
