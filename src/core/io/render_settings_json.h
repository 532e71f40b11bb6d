#pragma once

// For core's scene file only (nlohmann is private to core).
#include <nlohmann/json.hpp>

#include "core/base/input_error.h"
#include "core/scene/render_settings.h"

namespace voxscope::core {

/// A scene file's "settings" object: every row of renderSettingFields() that has a key, then
/// the settings that are not single values (background, crop, clip, iso, gradient opacity).
nlohmann::json settingsToJson(const RenderSettings& settings);

/// The settings of a scene file's "settings" object. A row's key that is absent keeps the
/// row's default (files written before the row read as they did); a value outside the row's
/// range or names is refused through err, naming the key.
RenderSettings settingsFromJson(const nlohmann::json& json, const InputErrorSource& err);

}  // namespace voxscope::core
