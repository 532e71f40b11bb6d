#include "cli/render_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "cli/look_options.h"
#include "core/base/input_error.h"
#include "core/scene/render_setting_fields.h"
#include "core/volume/value_domain.h"

namespace voxscope::cli {

namespace {

[[noreturn]] void failOption(std::string_view option, std::string_view expected,
                             std::string_view found) {
    throw core::InputError("--" + std::string(option) + ": expected " + std::string(expected) +
                           ", found '" + std::string(found) + "'");
}

// value must be one of the names; returns its index.
int choice(std::string_view option, const std::string& value,
           const std::vector<std::string_view>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (value == names[i]) {
            return int(i);
        }
    }
    std::string expected;
    for (const auto name : names) {
        expected += (expected.empty() ? "" : " or ") + std::string(name);
    }
    failOption(option, expected, value);
}

std::string rangeText(float low, float high) {
    return "a number from " + std::to_string(low) + " to " + std::to_string(high);
}

void requireRange(std::string_view option, float value, float low, float high) {
    if (!std::isfinite(value) || value < low || value > high) {
        failOption(option, rangeText(low, high), std::to_string(value));
    }
}

// The value of a render-setting option as typed: a number in the row's range, or one of its
// names.
float settingValue(const core::SettingField& field, const std::string& text) {
    if (field.kind != core::SettingKind::Number) {
        const std::optional<float> value = field.valueNamed(text);
        if (!value) {
            failOption(field.option, field.expectedNames(), text);
        }
        return *value;
    }
    float value = 0.0f;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !field.accepts(value)) {
        failOption(field.option, rangeText(field.low, field.high), text);
    }
    return value;
}

void applySettingOptions(const RenderOptions& options, core::RenderSettings& settings) {
    for (const core::SettingField& field : core::renderSettingFields()) {
        const auto given = options.settings.find(field.option);
        if (!field.option.empty() && given != options.settings.end()) {
            field.set(settings, settingValue(field, given->second));
        }
    }
}

// Every row of core::renderSettingFields() with an option name.
void addSettingOptions(CLI::App& command, RenderOptions& options) {
    for (const core::SettingField& field : core::renderSettingFields()) {
        if (!field.option.empty()) {
            command
                .add_option_function<std::string>(
                    "--" + std::string(field.option),
                    [&options, option = std::string(field.option)](const std::string& text) {
                        options.settings[option] = text;
                    },
                    std::string(field.help))
                ->type_name(field.kind == core::SettingKind::Number ? "FLOAT" : "TEXT");
        }
    }
    command.get_option("--shading")->each([&options](const std::string&) {
        options.shadingGiven = true;
    });
}

}  // namespace

void parseSize(const std::string& text, int& width, int& height) {
    const std::size_t x = text.find('x');
    const auto parse = [&](std::string_view part, int& value) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        return ec == std::errc() && end == part.data() + part.size() && value >= 1 &&
               value <= 16384;
    };
    const std::string_view all(text);
    if (x == std::string::npos || !parse(all.substr(0, x), width) ||
        !parse(all.substr(x + 1), height)) {
        failOption("size", "WxH with W and H from 1 to 16384", text);
    }
}

namespace {

// count comma-separated numbers, or none when the text is not exactly that.
std::optional<std::vector<float>> commaNumbers(const std::string& text, std::size_t count) {
    std::vector<float> numbers;
    std::string_view rest(text);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t comma = i + 1 < count ? rest.find(',') : rest.size();
        if (comma == std::string_view::npos) {
            return std::nullopt;
        }
        const std::string_view part = rest.substr(0, comma);
        float value = 0.0f;
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (ec != std::errc() || end != part.data() + part.size() || !std::isfinite(value)) {
            return std::nullopt;
        }
        numbers.push_back(value);
        rest = i + 1 < count ? rest.substr(comma + 1) : rest;
    }
    return numbers;
}

glm::vec3 parseBackground(const std::string& text) {
    const auto numbers = commaNumbers(text, 3);
    if (!numbers || std::any_of(numbers->begin(), numbers->end(),
                                [](float c) { return !(c >= 0.0f && c <= 1.0f); })) {
        failOption("background", "R,G,B with each in [0, 1]", text);
    }
    return {(*numbers)[0], (*numbers)[1], (*numbers)[2]};
}

core::CropBox parseCrop(const std::string& text) {
    const auto numbers = commaNumbers(text, 6);
    core::CropBox crop;
    if (numbers) {
        const std::vector<float>& n = *numbers;
        crop = {{n[0], n[2], n[4]}, {n[1], n[3], n[5]}};
    }
    if (!numbers || !crop.isValid()) {
        failOption("crop", "x0,x1,y0,y1,z0,z1 with 0 <= low < high <= 1 on each axis", text);
    }
    return crop;
}

core::ClipPlane parseClip(const std::string& text) {
    if (text.empty()) {
        return {};
    }
    const auto numbers = commaNumbers(text, 4);
    if (!numbers || glm::vec3((*numbers)[0], (*numbers)[1], (*numbers)[2]) == glm::vec3(0.0f)) {
        failOption("clip", "nx,ny,nz,d with a non-zero normal", text);
    }
    return {true, {(*numbers)[0], (*numbers)[1], (*numbers)[2]}, (*numbers)[3]};
}

}  // namespace

void addRenderOptions(CLI::App& command, RenderOptions& options) {
    command
        .add_option("FILE", options.source, "Volume file or DICOM folder, or phantom:NAME[:SIZE]")
        ->required();
    command.add_option(
        "--series", options.series,
        "DICOM series: UID or UID:stack (default: a file's own stack, a folder's largest)");
    addLookOptions(command, options.transferFunctionFile, options.preset, options.transferRange,
                   "the ramp (i, i, i, i) / 255");
    addSettingOptions(command, options);
    command.add_option("--iso", options.iso,
                       "Isosurface value in data units (default: the middle of [min, max])");
    command.add_option("--gradient-opacity", options.gradientOpacity,
                       "preset or off: a Slicer preset's gradientOpacity (opacity times a "
                       "factor of the gradient magnitude, data units per mm) applies in dvr, "
                       "or it is switched off");
    command.add_option("--size", options.size, "Image size WxH in pixels");
    command.add_option("--projection", options.projection, "perspective or orthographic");
    command.add_option("--azimuth", options.azimuth, "Camera azimuth in degrees");
    command.add_option("--elevation", options.elevation, "Camera elevation in degrees");
    command.add_option("--distance", options.distance, "Camera distance, in longest sides");
    command.add_option("--fov", options.fov, "Vertical field of view in degrees (perspective)");
    command.add_option("--ortho-height", options.orthoHeight,
                       "Visible height in longest sides (orthographic)");
    command.add_option("--background", options.background, "Background R,G,B in [0, 1]");
    command.add_option("--crop", options.crop,
                       "Keep the box between these fractions (0..1) of the volume along its "
                       "voxel axes: x0,x1,y0,y1,z0,z1");
    command.add_option("--clip", options.clip,
                       "Keep the half-space n.p >= d, p in node-local coordinates: nx,ny,nz,d");
    command.add_option("--renderer", options.renderer,
                       "gpu, cpu (the fast CPU ray caster) or reference (the CPU reference)");
    command.add_option("--threads", options.threads,
                       "CPU renderers: threads to use, 0 for all cores (the picture is the same)");
    command.add_option("--accumulate", options.accumulate,
                       "Average N jittered frames into the picture: the converged still image "
                       "(jitter is on for them)");
}

core::LookOptions lookOptions(const RenderOptions& options) {
    return {options.transferFunctionFile, options.preset, options.transferRange};
}

const char* rendererName(Renderer renderer) {
    switch (renderer) {
        case Renderer::Gpu:
            return "gpu";
        case Renderer::Cpu:
            return "cpu";
        case Renderer::Reference:
            return "reference";
    }
    return "gpu";
}

RenderJob makeRenderJob(const RenderOptions& options) {
    RenderJob job;
    core::checkLookOptions(lookOptions(options));  // refused before the volume is read
    core::RenderSettings& s = job.settings;
    applySettingOptions(options, s);
    if (options.iso && !std::isfinite(*options.iso)) {
        failOption("iso", "a finite number (data units)", std::to_string(*options.iso));
    }
    s.isoValue = options.iso;
    choice("gradient-opacity", options.gradientOpacity,
           {"preset", "off"});  // applied with the --tf
    requireRange("threads", float(options.threads), 0.0f, 1024.0f);
    job.threads = options.threads;
    s.background = parseBackground(options.background);
    s.crop = parseCrop(options.crop);
    s.clip = parseClip(options.clip);
    parseSize(options.size, job.width, job.height);

    core::OrbitCamera& camera = job.camera;
    camera.projection =
        choice("projection", options.projection, {"perspective", "orthographic"}) == 0
            ? core::Projection::Perspective
            : core::Projection::Orthographic;
    requireRange("azimuth", options.azimuth, -3600.0f, 3600.0f);
    requireRange("elevation", options.elevation, -89.9f, 89.9f);  // +Y up is undefined at 90
    requireRange("distance", options.distance, 0.0f, 1000.0f);
    requireRange("fov", options.fov, 1.0f, 170.0f);
    requireRange("ortho-height", options.orthoHeight, 0.001f, 1000.0f);
    camera.azimuthDeg = options.azimuth;
    camera.elevationDeg = options.elevation;
    camera.distance = options.distance;
    camera.fovDeg = options.fov;
    camera.orthoHeight = options.orthoHeight;
    job.renderer = Renderer(choice("renderer", options.renderer, {"gpu", "cpu", "reference"}));
    requireRange("accumulate", float(options.accumulate), 1.0f, 4096.0f);
    job.accumulate = options.accumulate;
    return job;
}

}  // namespace voxscope::cli
