#include "core/io/render_settings_json.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/io/json_input.h"
#include "core/scene/render_setting_fields.h"

namespace voxscope::core {

namespace {

using Json = nlohmann::json;

std::string numberText(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return std::string(text, end);
}

Json fieldToJson(const SettingField& field, const RenderSettings& s) {
    const float value = field.get(s);
    switch (field.kind) {
        case SettingKind::Number:
            return value;
        case SettingKind::Toggle:
            return value != 0.0f;
        case SettingKind::Choice:
            return std::string(field.names[std::size_t(value)]);
    }
    return nullptr;
}

float fieldFromJson(const SettingField& field, const Json& json, const InputErrorSource& err) {
    const std::string where = "volume settings " + std::string(field.key);
    if (field.kind == SettingKind::Toggle) {
        return json.get<bool>() ? 1.0f : 0.0f;
    }
    if (field.kind == SettingKind::Choice) {
        const std::string name = json.get<std::string>();
        const std::optional<float> value = field.valueNamed(name);
        if (!value) {
            err.fail(where, field.expectedNames(), quoteFound(name));
        }
        return *value;
    }
    const float value = json.get<float>();
    if (!field.accepts(value)) {
        err.fail(where, "a number from " + numberText(field.low) + " to " + numberText(field.high),
                 json.dump());
    }
    return value;
}

// {"enabled": bool, "max_magnitude": data units per mm, "factors": 256 numbers in [0, 1]}.
GradientOpacity gradientOpacityFromJson(const Json& json, const InputErrorSource& err) {
    const float maxMagnitude = json.at("max_magnitude").get<float>();
    if (!(maxMagnitude > 0.0f) || !std::isfinite(maxMagnitude)) {
        err.fail("volume settings gradient_opacity max_magnitude",
                 "a positive number (data units per mm)", json.at("max_magnitude").dump());
    }
    const Json& list = json.at("factors");
    if (!list.is_array() || list.size() != std::size_t(GradientOpacity::kEntryCount)) {
        err.fail("volume settings gradient_opacity factors",
                 std::to_string(GradientOpacity::kEntryCount) + " factors",
                 std::to_string(list.is_array() ? list.size() : 1) + " values");
    }
    GradientOpacity::Factors factors;
    for (std::size_t i = 0; i < factors.size(); ++i) {
        factors[i] = list[i].get<float>();
        if (!(factors[i] >= 0.0f && factors[i] <= 1.0f)) {
            err.fail("volume settings gradient_opacity factors", "factors in [0, 1]",
                     list[i].dump() + " at entry " + std::to_string(i));
        }
    }
    return GradientOpacity(json.at("enabled").get<bool>(), maxMagnitude, factors);
}

void cropFromJson(const Json& c, RenderSettings& s, const InputErrorSource& err) {
    if (!c.is_array() || c.size() != 6) {
        err.fail("volume settings crop", "6 fractions x0, x1, y0, y1, z0, z1",
                 std::to_string(c.is_array() ? c.size() : 1) + " values");
    }
    s.crop.low = {c[0].get<float>(), c[2].get<float>(), c[4].get<float>()};
    s.crop.high = {c[1].get<float>(), c[3].get<float>(), c[5].get<float>()};
    if (!s.crop.isValid()) {
        err.fail("volume settings crop", "0 <= low < high <= 1 on every axis", c.dump());
    }
}

// Settings that scenes written before them lack: no crop box or clip plane is the whole
// volume, no iso value the middle of its range, no gradient opacity none.
void laterSettingsFromJson(const Json& json, RenderSettings& s, const InputErrorSource& err) {
    if (json.contains("crop")) {
        cropFromJson(json.at("crop"), s, err);
    }
    if (json.contains("iso")) {
        const float iso = json.at("iso").get<float>();
        if (!std::isfinite(iso)) {
            err.fail("volume settings iso", "a finite number", json.at("iso").dump());
        }
        s.isoValue = iso;
    }
    if (json.contains("gradient_opacity")) {
        s.gradientOpacity = gradientOpacityFromJson(json.at("gradient_opacity"), err);
    }
    if (json.contains("clip")) {
        const Json& c = json.at("clip");
        s.clip.enabled = c.at("enabled").get<bool>();
        s.clip.normal = vec3From(c.at("normal"));
        s.clip.distance = c.at("distance").get<float>();
        if (s.clip.normal == glm::vec3(0.0f)) {
            err.fail("volume settings clip normal", "a non-zero vector", "0, 0, 0");
        }
    }
}

}  // namespace

Json settingsToJson(const RenderSettings& s) {
    Json json = Json::object();
    for (const SettingField& field : renderSettingFields()) {
        if (!field.key.empty()) {
            json[std::string(field.key)] = fieldToJson(field, s);
        }
    }
    json["background"] = toJson(s.background);
    json["crop"] = Json::array(
        {s.crop.low.x, s.crop.high.x, s.crop.low.y, s.crop.high.y, s.crop.low.z, s.crop.high.z});
    json["clip"] = {{"enabled", s.clip.enabled},
                    {"normal", toJson(s.clip.normal)},
                    {"distance", s.clip.distance}};
    if (s.isoValue) {
        json["iso"] = *s.isoValue;  // data units; absent: the middle of the volume's range
    }
    if (s.gradientOpacity != GradientOpacity()) {
        const GradientOpacity& g = s.gradientOpacity;
        json["gradient_opacity"] = {{"enabled", g.enabled()},
                                    {"max_magnitude", g.maxMagnitude()},  // data units per mm
                                    {"factors", g.factors()}};
    }
    return json;
}

RenderSettings settingsFromJson(const Json& json, const InputErrorSource& err) {
    RenderSettings s;
    for (const SettingField& field : renderSettingFields()) {
        const std::string key(field.key);
        if (!key.empty() && json.contains(key)) {
            field.set(s, fieldFromJson(field, json.at(key), err));
        }
    }
    s.background = vec3From(json.at("background"));
    laterSettingsFromJson(json, s, err);
    return s;
}

}  // namespace voxscope::core
