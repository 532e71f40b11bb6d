#pragma once

#include <array>

#include <Qt>

namespace voxscope::ui {

/// Keys 1-4 are the CT presets over a slice view (slice_commands::ctPresets), 0 the full range.
inline constexpr std::array<Qt::Key, 4> kPresetKeys{Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4};
inline constexpr Qt::Key kFullRangeKey = Qt::Key_0;

}  // namespace voxscope::ui
