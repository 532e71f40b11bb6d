#include "core/scene/render_setting_fields.h"

#include <array>
#include <cmath>
#include <type_traits>

namespace voxscope::core {

namespace {

template <class T>
float toFloat(T value) {
    if constexpr (std::is_enum_v<T>) {
        return float(int(value));
    } else {
        return float(value);
    }
}

template <class T>
T fromFloat(float value) {
    if constexpr (std::is_same_v<T, bool>) {
        return value != 0.0f;
    } else if constexpr (std::is_enum_v<T>) {
        return T(int(value));
    } else {
        return T(value);
    }
}

template <auto Member>
constexpr SettingAccess member{[](const RenderSettings& s) { return toFloat(s.*Member); },
                               [](RenderSettings& s, float value) {
                                   s.*Member =
                                       fromFloat<std::remove_cvref_t<decltype(s.*Member)>>(value);
                               }};

template <auto Member>
constexpr SettingAccess phongMember{
    [](const RenderSettings& s) { return s.phong.*Member; },
    [](RenderSettings& s, float value) { s.phong.*Member = value; }};

bool isDvr(const RenderSettings& s) { return s.mode == RenderMode::DirectVolumeRendering; }
bool canShade(const RenderSettings& s) { return isDvr(s) || s.mode == RenderMode::Isosurface; }

// renderModeName's words, in RenderMode's order.
const std::array<std::string_view, 5> kModeNames{
    renderModeName(RenderMode::DirectVolumeRendering),
    renderModeName(RenderMode::MaximumIntensityProjection),
    renderModeName(RenderMode::MinimumIntensityProjection),
    renderModeName(RenderMode::AverageIntensityProjection), renderModeName(RenderMode::Isosurface)};
constexpr std::array<std::string_view, 5> kModeLabels{"Direct volume rendering",
                                                      "Maximum intensity", "Minimum intensity",
                                                      "Average intensity", "Isosurface"};
constexpr std::array<std::string_view, 2> kCompositingNames{"front-to-back", "back-to-front"};
constexpr std::array<std::string_view, 2> kCompositingLabels{"Front to back", "Back to front"};
constexpr std::array<std::string_view, 2> kGradientsNames{"on-the-fly", "precomputed"};
constexpr std::array<std::string_view, 2> kPipelineNames{"fragment", "compute"};
constexpr std::array<std::string_view, 2> kToggleNames{"off", "on"};  // by value

// A number row's range is what the panel, the scene file and the command line all accept:
// shininess starts at 0 because a Slicer preset's specularPower may.
const std::array<SettingField, 13> kFields{{
    {.kind = SettingKind::Choice,
     .key = "mode",
     .option = "mode",
     .label = "Mode",
     .help = "dvr, mip, minip (minimum intensity), average (mean intensity) or iso (shaded "
             "isosurface)",
     .access = member<&RenderSettings::mode>,
     .names = kModeNames,
     .labels = kModeLabels},
    {.kind = SettingKind::Choice,
     .key = "compositing",
     .option = "compositing",
     .label = "Compositing",
     .help = "front-to-back or back-to-front",
     .access = member<&RenderSettings::compositing>,
     .names = kCompositingNames,
     .labels = kCompositingLabels,
     .applies = isDvr},
    {.kind = SettingKind::Toggle,
     .key = "shading",
     .option = "shading",
     .label = "Lighting (Phong, central-difference gradients)",
     .help = "on or off: Phong lighting (dvr, iso)",
     .access = member<&RenderSettings::shading>,
     .applies = canShade},
    {.key = "ambient",
     .label = "Ambient",
     .help = "Phong ambient coefficient",
     .access = phongMember<&PhongMaterial::ambient>,
     .low = 0.0f,
     .high = 1.0f,
     .step = 0.05f,
     .decimals = 2,
     .applies = shades},
    {.key = "diffuse",
     .label = "Diffuse",
     .help = "Phong diffuse coefficient",
     .access = phongMember<&PhongMaterial::diffuse>,
     .low = 0.0f,
     .high = 1.0f,
     .step = 0.05f,
     .decimals = 2,
     .applies = shades},
    {.key = "specular",
     .label = "Specular",
     .help = "Phong specular coefficient",
     .access = phongMember<&PhongMaterial::specular>,
     .low = 0.0f,
     .high = 1.0f,
     .step = 0.05f,
     .decimals = 2,
     .applies = shades},
    {.key = "shininess",
     .label = "Shininess",
     .help = "Phong specular exponent",
     .access = phongMember<&PhongMaterial::shininess>,
     .low = 0.0f,
     .high = 256.0f,
     .step = 2.0f,
     .decimals = 0,
     .applies = shades},
    {.key = "gradient_step",
     .option = "gradient-step",
     .label = "Gradient step h (voxels)",
     .help = "Central-difference step h in voxels",
     .access = member<&RenderSettings::gradientStepVoxels>,
     .low = 0.01f,
     .high = 16.0f,
     .step = 0.25f,
     .decimals = 2,
     .applies = shades},
    {.key = "step",
     .option = "step",
     .label = "Sample step (voxels)",
     .help = "Sample distance in voxels",
     .access = member<&RenderSettings::stepVoxels>,
     .low = 0.01f,
     .high = 16.0f,
     .step = 0.05f,
     .decimals = 2},
    {.kind = SettingKind::Toggle,
     .key = "jitter",
     .option = "jitter",
     .label = "Jitter ray starts",
     .help = "on or off: ray-start jitter",
     .access = member<&RenderSettings::jitter>},
    // How the picture is made, not what it shows: options only, never saved.
    {.kind = SettingKind::Toggle,
     .option = "skipping",
     .help = "on or off: empty-space skipping (the picture is the same)",
     .access = member<&RenderSettings::emptySpaceSkipping>},
    {.kind = SettingKind::Choice,
     .option = "gradients",
     .help = "precomputed (one texel read, h = 1) or on-the-fly (six samples, any h): where "
             "shading's central differences come from",
     .access = member<&RenderSettings::gradients>,
     .names = kGradientsNames},
    {.kind = SettingKind::Choice,
     .option = "pipeline",
     .help = "fragment or compute (OpenGL 4.3): the GPU stage that marches the rays (the picture "
             "is the same)",
     .access = member<&RenderSettings::pipeline>,
     .names = kPipelineNames},
}};

std::span<const std::string_view> namesOf(const SettingField& field) {
    return field.kind == SettingKind::Toggle ? std::span<const std::string_view>(kToggleNames)
                                             : field.names;
}

}  // namespace

bool SettingField::accepts(float value) const {
    if (kind == SettingKind::Number) {
        return value >= low && value <= high;
    }
    const float count = float(namesOf(*this).size());
    return value >= 0.0f && value < count && value == std::floor(value);
}

std::optional<float> SettingField::valueNamed(std::string_view name) const {
    const std::span<const std::string_view> all = namesOf(*this);
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (name == all[i]) {
            return float(i);
        }
    }
    return std::nullopt;
}

std::string SettingField::expectedNames() const {
    // Toggles read "on or off", as a person says it, though "off" is value 0.
    if (kind == SettingKind::Toggle) {
        return "on or off";
    }
    std::string expected;
    for (std::size_t i = 0; i < names.size(); ++i) {
        expected += std::string(i == 0                  ? ""
                                : i + 1 == names.size() ? " or "
                                                        : ", ") +
                    std::string(names[i]);
    }
    return expected;
}

std::span<const SettingField> renderSettingFields() { return kFields; }

const SettingField* settingFieldWithKey(std::string_view key) {
    for (const SettingField& field : kFields) {
        if (!key.empty() && field.key == key) {
            return &field;
        }
    }
    return nullptr;
}

const SettingField* settingFieldWithOption(std::string_view option) {
    for (const SettingField& field : kFields) {
        if (!option.empty() && field.option == option) {
            return &field;
        }
    }
    return nullptr;
}

}  // namespace voxscope::core
