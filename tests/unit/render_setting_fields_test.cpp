// The table of render settings (core::renderSettingFields()): its rows are consistent, and
// each one goes through the scene file and the command line and back.
#include "core/scene/render_setting_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli/render_options.h"
#include "core/base/input_error.h"
#include "core/io/scene_io.h"
#include "scene_contents.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;

std::span<const SettingField> fields() { return renderSettingFields(); }

// Values of a row other than its default: a choice's other names, a toggle's other state, the
// ends and the middle of a number's range.
std::vector<float> otherValues(const SettingField& field) {
    const float current = field.get(RenderSettings());
    std::vector<float> values;
    if (field.kind == SettingKind::Number) {
        for (const float value : {field.low, field.high, 0.5f * (field.low + field.high)}) {
            if (value != current) {
                values.push_back(value);
            }
        }
        return values;
    }
    const std::size_t count = field.kind == SettingKind::Toggle ? 2 : field.names.size();
    for (std::size_t i = 0; i < count; ++i) {
        if (float(i) != current) {
            values.push_back(float(i));
        }
    }
    return values;
}

nlohmann::json settingsJson(const RenderSettings& settings) {
    return nlohmann::json::parse(
        formatScene(test::phantomSceneWith(settings)))["volume"]["settings"];
}

RenderSettings readSettings(const nlohmann::json& settings) {
    nlohmann::json scene =
        nlohmann::json::parse(formatScene(test::phantomSceneWith(RenderSettings())));
    scene["volume"]["settings"] = settings;
    return parseScene(scene.dump(), "settings.scene.json").volume->settings;
}

std::string refusal(const nlohmann::json& settings) {
    try {
        readSettings(settings);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted " << settings.dump();
    return {};
}

TEST(RenderSettingFields, KeysOptionsAndLabelsAreEachUniqueAndEveryRowHasAFrontEnd) {
    std::set<std::string_view> keys, options, labels;
    for (const SettingField& field : fields()) {
        EXPECT_FALSE(field.key.empty() && field.option.empty() && field.label.empty());
        EXPECT_FALSE(field.help.empty()) << field.key << field.option;
        EXPECT_TRUE(field.key.empty() || keys.insert(field.key).second) << field.key;
        EXPECT_TRUE(field.option.empty() || options.insert(field.option).second) << field.option;
        EXPECT_TRUE(field.label.empty() || labels.insert(field.label).second) << field.label;
    }
    // The lookups find each row by its own key and option.
    for (const SettingField& field : fields()) {
        if (!field.key.empty()) {
            EXPECT_EQ(settingFieldWithKey(field.key), &field);
        }
        if (!field.option.empty()) {
            EXPECT_EQ(settingFieldWithOption(field.option), &field);
        }
    }
    EXPECT_EQ(settingFieldWithKey("no such key"), nullptr);
    EXPECT_EQ(settingFieldWithKey(""), nullptr);
}

TEST(RenderSettingFields, TheOptionsAreTheContractsRenderSettingOptions) {
    std::set<std::string_view> options;
    for (const SettingField& field : fields()) {
        if (!field.option.empty()) {
            options.insert(field.option);
        }
    }
    EXPECT_EQ(options,
              (std::set<std::string_view>{"mode", "compositing", "shading", "step", "gradient-step",
                                          "jitter", "skipping", "gradients", "pipeline"}));
}

TEST(RenderSettingFields, NumberRangesHoldTheirDefaultAndTheSpinBoxStepsFitThem) {
    const RenderSettings defaults;
    for (const SettingField& field : fields()) {
        if (field.kind != SettingKind::Number) {
            EXPECT_TRUE(field.accepts(field.get(defaults))) << field.key;
            continue;
        }
        EXPECT_LT(field.low, field.high) << field.key;
        EXPECT_GT(field.step, 0.0f) << field.key;
        EXPECT_LE(field.step, field.high - field.low) << field.key;
        EXPECT_TRUE(field.accepts(field.get(defaults))) << field.key;
        // The panel shows the step and both ends with its decimals.
        const float scale = std::pow(10.0f, float(field.decimals));
        for (const float value : {field.step, field.low, field.high}) {
            EXPECT_NEAR(value * scale, std::round(value * scale), 1e-3f) << field.key;
        }
        EXPECT_FALSE(field.accepts(std::nextafter(field.low, -1e9f))) << field.key;
        EXPECT_FALSE(field.accepts(std::nextafter(field.high, 1e9f))) << field.key;
        EXPECT_FALSE(field.accepts(NAN)) << field.key;
    }
}

TEST(RenderSettingFields, ChoicesHaveDistinctNamesAndTheirPanelWordsMatchThem) {
    for (const SettingField& field : fields()) {
        if (field.kind == SettingKind::Choice) {
            ASSERT_GE(field.names.size(), 2u) << field.option;
            EXPECT_EQ(std::set<std::string_view>(field.names.begin(), field.names.end()).size(),
                      field.names.size());
            EXPECT_EQ(field.labels.size(), field.label.empty() ? 0 : field.names.size());
            for (std::size_t i = 0; i < field.names.size(); ++i) {
                EXPECT_EQ(field.valueNamed(field.names[i]), float(i));
            }
            EXPECT_FALSE(field.accepts(float(field.names.size())));
        } else {
            EXPECT_TRUE(field.names.empty());
        }
    }
    EXPECT_EQ(settingFieldWithKey("mode")->expectedNames(), "dvr, mip, minip, average or iso");
    EXPECT_EQ(settingFieldWithKey("jitter")->expectedNames(), "on or off");
    EXPECT_EQ(settingFieldWithKey("jitter")->valueNamed("on"), 1.0f);
    EXPECT_EQ(settingFieldWithKey("jitter")->valueNamed("off"), 0.0f);
    EXPECT_EQ(settingFieldWithKey("jitter")->valueNamed("yes"), std::nullopt);
}

TEST(RenderSettingFields, EachRowReadsAndWritesItsOwnMember) {
    // Set through one row, every other row still reads its default.
    for (const SettingField& field : fields()) {
        for (const float value : otherValues(field)) {
            RenderSettings settings;
            field.set(settings, value);
            EXPECT_EQ(field.get(settings), value) << field.key << field.option;
            EXPECT_NE(settings, RenderSettings()) << field.key << field.option;
            for (const SettingField& other : fields()) {
                if (&other != &field) {
                    EXPECT_EQ(other.get(settings), other.get(RenderSettings()))
                        << field.key << field.option << " changed " << other.key << other.option;
                }
            }
        }
    }
    RenderSettings settings;
    settingFieldWithKey("ambient")->set(settings, 0.35f);
    settingFieldWithKey("mode")->set(settings, 4.0f);
    EXPECT_EQ(settings.phong.ambient, 0.35f);
    EXPECT_EQ(settings.mode, RenderMode::Isosurface);
}

TEST(RenderSettingFields, EachSavedRowRoundTripsThroughTheSceneFileUnderItsKey) {
    for (const SettingField& field : fields()) {
        if (field.key.empty()) {
            continue;
        }
        for (const float value : otherValues(field)) {
            RenderSettings settings;
            field.set(settings, value);
            const nlohmann::json json = settingsJson(settings);
            const nlohmann::json& saved = json.at(std::string(field.key));
            switch (field.kind) {
                case SettingKind::Number:
                    EXPECT_EQ(saved.get<float>(), value) << field.key;
                    break;
                case SettingKind::Toggle:
                    EXPECT_EQ(saved.get<bool>(), value != 0.0f) << field.key;
                    break;
                case SettingKind::Choice:
                    EXPECT_EQ(saved.get<std::string>(), field.names[std::size_t(value)]);
                    break;
            }
            EXPECT_EQ(readSettings(json), settings) << field.key << " = " << saved.dump();
        }
    }
}

TEST(RenderSettingFields, ARowOutsideItsRangeOrNamesIsRefusedNamingItsKey) {
    const nlohmann::json defaults = settingsJson(RenderSettings());
    for (const SettingField& field : fields()) {
        if (field.key.empty() || field.kind == SettingKind::Toggle) {
            continue;
        }
        nlohmann::json bad = defaults;
        const std::string key(field.key);
        if (field.kind == SettingKind::Number) {
            bad[key] = field.high + 1.0f;
            EXPECT_THAT(refusal(bad), HasSubstr("settings " + key + ": expected a number from"));
            bad[key] = field.low - 1.0f;
            EXPECT_THAT(refusal(bad), HasSubstr("settings " + key));
        } else {
            bad[key] = "teapot";
            EXPECT_THAT(refusal(bad), HasSubstr("settings " + key + ": expected " +
                                                field.expectedNames() + ", found 'teapot'"));
        }
    }
}

TEST(RenderSettingFields, ARowMissingFromAFileKeepsItsDefault) {
    RenderSettings changed;
    changed.stepVoxels = 0.25f;
    changed.phong.shininess = 40.0f;
    nlohmann::json json = settingsJson(changed);
    json.erase("shininess");
    RenderSettings expected = changed;
    expected.phong.shininess = RenderSettings().phong.shininess;
    EXPECT_EQ(readSettings(json), expected);
}

cli::RenderJob jobFrom(std::vector<std::string> arguments) {
    CLI::App app;
    cli::RenderOptions options;
    cli::addRenderOptions(app, options);
    arguments.insert(arguments.begin(), "phantom:shepp-logan:16");
    std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
    app.parse(reversed);
    return cli::makeRenderJob(options);
}

std::string optionText(const SettingField& field, float value) {
    if (field.kind == SettingKind::Number) {
        char text[32];
        return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
    }
    if (field.kind == SettingKind::Toggle) {
        return value != 0.0f ? "on" : "off";
    }
    return std::string(field.names[std::size_t(value)]);
}

TEST(RenderSettingFields, EachOptionSetsItsRowAndTheOthersKeepTheirDefaults) {
    EXPECT_EQ(jobFrom({}).settings, RenderSettings());
    for (const SettingField& field : fields()) {
        if (field.option.empty()) {
            continue;
        }
        for (const float value : otherValues(field)) {
            RenderSettings expected;
            field.set(expected, value);
            const std::string text = optionText(field, value);
            EXPECT_EQ(jobFrom({"--" + std::string(field.option), text}).settings, expected)
                << "--" << field.option << " " << text;
        }
    }
}

TEST(RenderSettingFields, AnOptionOutsideItsRowIsRefusedNamingIt) {
    for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
             {"step", "0"},
             {"step", "16.5"},
             {"step", "abc"},
             {"gradient-step", "0.001"},
             {"mode", "xray"},
             {"shading", "maybe"},
             {"gradients", "sobel"},
         }) {
        try {
            jobFrom({"--" + option, value});
            ADD_FAILURE() << "accepted --" << option << " " << value;
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr("--" + option + ": expected ")) << e.what();
            EXPECT_THAT(e.what(), HasSubstr("'" + value + "'")) << e.what();
        }
    }
}

bool shadingGiven(std::vector<std::string> reversedArguments) {
    CLI::App app;
    cli::RenderOptions options;
    cli::addRenderOptions(app, options);
    app.parse(reversedArguments);
    return options.shadingGiven;
}

// A Slicer preset's shading applies unless --shading is given.
TEST(RenderSettingFields, ShadingGivenOnTheCommandLineIsKnown) {
    EXPECT_FALSE(shadingGiven({"phantom:shepp-logan:16"}));
    EXPECT_FALSE(shadingGiven({"off", "--jitter", "phantom:shepp-logan:16"}));
    EXPECT_TRUE(shadingGiven({"on", "--shading", "phantom:shepp-logan:16"}));
}

}  // namespace
}  // namespace voxscope::core
