#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/scene/render_settings.h"

namespace voxscope::core {

/// A number in a range, on or off, or one of a list of names (an enum, by its order).
enum class SettingKind { Number, Toggle, Choice };

/// Reads and writes one setting of a RenderSettings as a float: a Number as it is, a Toggle as
/// 0 or 1, a Choice as the index of its name. One type for every row, so that the front ends
/// iterate one table.
struct SettingAccess {
    float (*get)(const RenderSettings&);
    void (*set)(RenderSettings&, float);
};

/// One render setting as the settings panel, the scene file and the command line see it
/// (Inviwo's Property): a row of renderSettingFields(). Adding a numeric setting means a
/// member of RenderSettings, a row here, and its shader and marcher code.
struct SettingField {
    SettingKind kind = SettingKind::Number;
    std::string_view key{};     // in a scene file's "settings"; empty: never saved
    std::string_view option{};  // the render and bench option, without "--"; empty: none
    std::string_view label{};   // the settings panel's label; empty: not in the panel
    std::string_view help{};    // the option's help and the panel control's tooltip
    SettingAccess access{};
    // Number: the values accepted from every front end, inclusive, and the panel's spin box
    // step and decimals.
    float low = 0.0f;
    float high = 0.0f;
    float step = 0.0f;
    int decimals = 0;
    // Choice: the names (scene file and option) in the enum's order, and the panel's words for
    // them in the same order.
    std::span<const std::string_view> names{};
    std::span<const std::string_view> labels{};
    // Whether the setting changes the picture of these settings (the panel greys it out
    // otherwise); null: always.
    bool (*applies)(const RenderSettings&) = nullptr;

    float get(const RenderSettings& settings) const { return access.get(settings); }
    void set(RenderSettings& settings, float value) const { access.set(settings, value); }
    bool appliesTo(const RenderSettings& settings) const {
        return applies == nullptr || applies(settings);
    }
    /// Number: within [low, high] (NaN is not); Toggle: 0 or 1; Choice: the index of a name.
    bool accepts(float value) const;
    /// The value of a name: "on" or "off" (Toggle), one of names (Choice); none otherwise.
    std::optional<float> valueNamed(std::string_view name) const;
    /// The names valueNamed accepts, as a message lists them: "on or off".
    std::string expectedNames() const;
};

/// Every render setting that a person chooses, in the settings panel's order.
std::span<const SettingField> renderSettingFields();

/// The row with this scene-file key or option; null for none.
const SettingField* settingFieldWithKey(std::string_view key);
const SettingField* settingFieldWithOption(std::string_view option);

}  // namespace voxscope::core
