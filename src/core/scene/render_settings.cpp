#include "core/scene/render_settings.h"

#include <array>

namespace voxscope::core {

namespace {

constexpr std::array<const char*, 4> kModeNames{"dvr", "mip", "minip", "average"};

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

}  // namespace voxscope::core
