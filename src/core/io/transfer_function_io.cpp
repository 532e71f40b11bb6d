#include "core/io/transfer_function_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/json_input.h"

namespace voxscope::core {

namespace {

using Json = nlohmann::json;

// A preset of 256 points is about 20 kB; ParaView's whole built-in list is under 1 MB.
constexpr std::uintmax_t kMaxPresetFileBytes = 16 * 1024 * 1024;

// One control point of a ParaView list: its x and the values that follow it.
struct ControlPoint {
    double x;
    std::array<double, 3> values;  // r, g, b for RGBPoints; alpha in [0] for Points
};

std::string describe(const Json& value) {
    return std::string(value.type_name()) + " " + value.dump().substr(0, 40);
}

const Json& selectPreset(const Json& root, std::string_view presetName,
                         const InputErrorSource& err) {
    if (!root.is_array() || root.empty()) {
        err.fail("", "a JSON array of ParaView presets", describe(root));
    }
    for (const Json& preset : root) {
        if (!preset.is_object()) {
            err.fail("", "each preset to be a JSON object", describe(preset));
        }
    }
    if (presetName.empty()) {
        return root.front();
    }
    for (const Json& preset : root) {
        const auto name = preset.find("Name");
        if (name != preset.end() && name->is_string() && *name == presetName) {
            return preset;
        }
    }
    err.fail("", "a preset named '" + std::string(presetName) + "'", "none");
}

// Reads a flat list of (x, v0, v1, ...) groups of `stride` numbers; `valuesInUnit` of the
// values after x must lie in [0, 1] (the others, midpoint and sharpness, only be numbers).
std::vector<ControlPoint> readControlPoints(const Json& list, const std::string& key, int stride,
                                            int valuesInUnit, const InputErrorSource& err) {
    if (!list.is_array()) {
        err.fail(key, "an array of numbers", describe(list));
    }
    for (const Json& number : list) {
        if (!number.is_number() || !std::isfinite(number.get<double>())) {
            err.fail(key, "only finite numbers", describe(number));
        }
    }
    if (list.size() % stride != 0 || list.size() < 2 * std::size_t(stride)) {
        err.fail(key, "at least 2 points of " + std::to_string(stride) + " numbers each",
                 std::to_string(list.size()) + " numbers");
    }
    std::vector<ControlPoint> points;
    for (std::size_t i = 0; i < list.size(); i += stride) {
        ControlPoint point{list[i].get<double>(), {0.0, 0.0, 0.0}};
        for (int v = 0; v < valuesInUnit; ++v) {
            const double value = list[i + 1 + v].get<double>();
            if (value < 0.0 || value > 1.0) {
                err.fail(key, "values in [0, 1]",
                         std::to_string(value) + " at point " + std::to_string(i / stride));
            }
            point.values[v] = value;
        }
        points.push_back(point);
    }
    std::stable_sort(points.begin(), points.end(),
                     [](const ControlPoint& a, const ControlPoint& b) { return a.x < b.x; });
    if (!(points.back().x > points.front().x)) {
        err.fail(key, "points spanning a range of x", "all at x = " + std::to_string(points[0].x));
    }
    return points;
}

// The x of entry i over [x0, x1]. Computing it as x0 + (x1 - x0) * i / 255 keeps x exact for
// integer point positions, and formatTransferFunction writes x the same way, so that the sampled
// x is exactly the point's x and a 256-point file reads back bit for bit.
double entryX(double x0, double x1, int entry) {
    return x0 + (x1 - x0) * entry / double(kTransferEntryCount - 1);
}

// The values at x, linear between the surrounding points (std::lerp is exact at both ends), the
// end values outside them.
std::array<double, 3> sampleAt(const std::vector<ControlPoint>& points, double x) {
    const auto after =
        std::upper_bound(points.begin(), points.end(), x,
                         [](double value, const ControlPoint& p) { return value < p.x; });
    if (after == points.end()) {
        return points.back().values;
    }
    if (after == points.begin()) {
        return points.front().values;
    }
    const ControlPoint& right = *after;
    const ControlPoint& left = *(after - 1);
    const double t = (x - left.x) / (right.x - left.x);
    std::array<double, 3> values;
    for (int v = 0; v < 3; ++v) {
        values[v] = std::lerp(left.values[v], right.values[v], t);
    }
    return values;
}

// The x range a list's entries are sampled over: its own (stretched), or the file's.
DataRange sampledRange(const std::vector<ControlPoint>& points, PresetX x, DataRange fileRange) {
    return x == PresetX::Stretched ? DataRange{points.front().x, points.back().x} : fileRange;
}

TransferFunction sampleTransferFunction(const std::vector<ControlPoint>& colours,
                                        const std::vector<ControlPoint>* alphas, PresetX x,
                                        DataRange fileRange) {
    const DataRange colourRange = sampledRange(colours, x, fileRange);
    const DataRange alphaRange = alphas ? sampledRange(*alphas, x, fileRange) : DataRange{};
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        const auto rgb = sampleAt(colours, entryX(colourRange.low, colourRange.high, i));
        const float alpha =
            alphas ? float(sampleAt(*alphas, entryX(alphaRange.low, alphaRange.high, i))[0])
                   : TransferFunction::rampEntry(i).a;
        function.setEntry(i, {float(rgb[0]), float(rgb[1]), float(rgb[2]), alpha});
    }
    return function;
}

void appendNumber(std::string& out, double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

}  // namespace

NamedTransferFunction parseTransferFunction(std::string_view json, std::string_view sourceName,
                                            std::string_view presetName, PresetX x) {
    const InputErrorSource err(sourceName);
    const Json root = parseJsonOrRefuse(json, err, "a JSON ParaView preset");
    const Json& preset = selectPreset(root, presetName, err);
    const auto rgbPoints = preset.find("RGBPoints");
    if (rgbPoints == preset.end()) {
        err.fail("", "an \"RGBPoints\" list in the preset", "none");
    }
    const auto colours = readControlPoints(*rgbPoints, "RGBPoints", 4, 3, err);
    const auto alphaPoints = preset.find("Points");
    std::vector<ControlPoint> alphas;
    if (alphaPoints != preset.end()) {
        alphas = readControlPoints(*alphaPoints, "Points", 4, 1, err);
    }
    NamedTransferFunction result;
    const auto name = preset.find("Name");
    if (name != preset.end() && name->is_string()) {
        result.name = name->get<std::string>();
    }
    result.fileRange = {colours.front().x, colours.back().x};
    if (!alphas.empty()) {
        result.fileRange = {std::min(result.fileRange.low, alphas.front().x),
                            std::max(result.fileRange.high, alphas.back().x)};
    }
    result.function =
        sampleTransferFunction(colours, alphas.empty() ? nullptr : &alphas, x, result.fileRange);
    return result;
}

NamedTransferFunction readTransferFunction(const std::filesystem::path& path,
                                           std::string_view presetName, PresetX x) {
    return parseTransferFunction(readWholeFile(path, kMaxPresetFileBytes), path.string(),
                                 presetName, x);
}

std::string formatTransferFunction(const TransferFunction& function, std::string_view name,
                                   DataRange range) {
    std::string rgb, alpha;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        const glm::vec4 e = function.entry(i);
        const char* separator = i + 1 < kTransferEntryCount ? ",\n" : "\n";
        std::string x;
        appendNumber(x, entryX(range.low, range.high, i));
        rgb += "      " + x;
        for (int c = 0; c < 3; ++c) {
            rgb += ", ";
            appendNumber(rgb, double(e[c]));
        }
        rgb += separator;
        alpha += "      " + x + ", ";
        appendNumber(alpha, double(e.a));
        alpha += std::string(", 0.5, 0") + separator;
    }
    return "[\n  {\n    \"Name\": " + Json(std::string(name)).dump() +
           ",\n    \"ColorSpace\": \"RGB\",\n    \"RGBPoints\": [\n" + rgb +
           "    ],\n    \"Points\": [\n" + alpha + "    ]\n  }\n]\n";
}

void writeTransferFunction(const std::filesystem::path& path, const TransferFunction& function,
                           std::string_view name, DataRange range) {
    writeFileAtomically(path, formatTransferFunction(function, name, range));
}

}  // namespace voxscope::core
