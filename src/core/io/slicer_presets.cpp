#include "core/io/slicer_presets.h"

#include <expat.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"

namespace voxscope::core {

namespace {

// Slicer's own presets.xml is 12 kB; this leaves room for a large collection of presets.
constexpr std::uintmax_t kMaxPresetFileBytes = 16 * 1024 * 1024;

using Attributes = std::vector<std::pair<std::string, std::string>>;

// A VolumeProperty element as expat reports it, before any of it is checked.
struct RawElement {
    unsigned long line = 0;
    Attributes attributes;
};

// What the expat callbacks collect. They never throw (the exception would cross expat's C
// frames); a refusal is recorded and the parser stopped, then reported after XML_Parse.
struct ParseState {
    XML_Parser parser = nullptr;
    std::vector<RawElement> elements;
    std::string refusal;
};

void XMLCALL onStartElement(void* data, const XML_Char* name, const XML_Char** attributes) {
    auto& state = *static_cast<ParseState*>(data);
    if (std::strcmp(name, "VolumeProperty") != 0) {
        return;
    }
    RawElement element{XML_GetCurrentLineNumber(state.parser), {}};
    for (int i = 0; attributes[i] != nullptr; i += 2) {
        element.attributes.emplace_back(attributes[i], attributes[i + 1]);
    }
    state.elements.push_back(std::move(element));
}

void XMLCALL onDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
    // A preset file needs no DTD; refusing one keeps entity expansion out altogether.
    auto& state = *static_cast<ParseState*>(data);
    state.refusal = "a DOCTYPE declaration";
    XML_StopParser(state.parser, XML_FALSE);
}

std::vector<RawElement> parseXml(std::string_view xml, const InputErrorSource& err) {
    ParseState state;
    state.parser = XML_ParserCreate(nullptr);
    if (state.parser == nullptr) {
        throw std::bad_alloc();
    }
    XML_SetUserData(state.parser, &state);
    XML_SetStartElementHandler(state.parser, onStartElement);
    XML_SetStartDoctypeDeclHandler(state.parser, onDoctype);
    // The file is at most kMaxPresetFileBytes, so its size fits expat's int.
    const XML_Status status = XML_Parse(state.parser, xml.data(), int(xml.size()), XML_TRUE);
    const std::string line = "line " + std::to_string(XML_GetCurrentLineNumber(state.parser));
    const XML_LChar* error = XML_ErrorString(XML_GetErrorCode(state.parser));  // null: none
    const std::string problem = error != nullptr ? error : "an error";
    XML_ParserFree(state.parser);
    if (!state.refusal.empty()) {
        err.fail(line, "a presets.xml without a DTD", state.refusal);
    }
    if (status != XML_STATUS_OK) {
        err.fail(line, "well-formed XML", problem);
    }
    if (state.elements.empty()) {
        err.fail("", "a presets.xml with VolumeProperty elements", "none");
    }
    return std::move(state.elements);
}

const std::string* findAttribute(const Attributes& attributes, std::string_view key) {
    for (const auto& [name, value] : attributes) {
        if (name == key) {
            return &value;
        }
    }
    return nullptr;
}

void appendNumber(std::string& out, double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

// The whitespace-separated numbers of an attribute; refuses anything that is not a finite one.
std::vector<double> readNumbers(const std::string& text, const std::string& where,
                                const InputErrorSource& err) {
    std::vector<double> numbers;
    const char* p = text.data();
    const char* const end = text.data() + text.size();
    while (true) {
        while (p != end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) {
            ++p;
        }
        if (p == end) {
            return numbers;
        }
        double value = 0.0;
        const auto [next, ec] = std::from_chars(p, end, value);
        if (ec != std::errc() || !std::isfinite(value) ||
            (next != end && *next != ' ' && *next != '\t' && *next != '\n' && *next != '\r')) {
            const char* wordEnd = std::find_if(p, end, [](char c) { return c == ' '; });
            err.fail(where, "finite numbers", quoteFound(std::string_view(p, wordEnd - p)));
        }
        numbers.push_back(value);
        p = next;
    }
}

// "N v1 v2 ... vN": the N values after the count, in groups of `stride`, at least one group.
std::vector<double> readCountedList(const std::string& text, int stride, const std::string& where,
                                    const InputErrorSource& err) {
    std::vector<double> numbers = readNumbers(text, where, err);
    if (numbers.empty()) {
        err.fail(where, "a count and then that many numbers", "nothing");
    }
    const double count = numbers.front();
    numbers.erase(numbers.begin());
    if (count != double(numbers.size())) {
        std::string found = "N = ";
        appendNumber(found, count);
        found.append(" followed by ").append(std::to_string(numbers.size())).append(" numbers");
        err.fail(where, "N, the count of the numbers after it, first", found);
    }
    if (numbers.empty() || numbers.size() % std::size_t(stride) != 0) {
        std::string expected = "at least one point, each of ";
        expected.append(std::to_string(stride)).append(" numbers");
        err.fail(where, expected, std::to_string(numbers.size()) + " numbers");
    }
    return numbers;
}

void requireUnit(double value, std::size_t point, const std::string& where,
                 const InputErrorSource& err) {
    if (value < 0.0 || value > 1.0) {
        std::string found = std::to_string(value);
        found.append(" at point ").append(std::to_string(point));
        err.fail(where, "values in [0, 1]", found);
    }
}

// Sorted by x; of points at one x the last one read stays (vtkPiecewiseFunction::AddPoint).
template <class Point>
std::vector<Point> sortedKeepingLast(std::vector<Point> points) {
    std::stable_sort(points.begin(), points.end(),
                     [](const Point& a, const Point& b) { return a.x < b.x; });
    std::vector<Point> kept;
    for (const Point& point : points) {
        if (!kept.empty() && kept.back().x == point.x) {
            kept.back() = point;
        } else {
            kept.push_back(point);
        }
    }
    return kept;
}

std::vector<PiecewisePoint> readPiecewise(const std::string& text, const std::string& where,
                                          const InputErrorSource& err) {
    const std::vector<double> numbers = readCountedList(text, 2, where, err);
    std::vector<PiecewisePoint> points;
    for (std::size_t i = 0; i < numbers.size(); i += 2) {
        requireUnit(numbers[i + 1], i / 2, where, err);
        points.push_back({numbers[i], numbers[i + 1]});
    }
    return sortedKeepingLast(std::move(points));
}

std::vector<ColorPoint> readColors(const std::string& text, const std::string& where,
                                   const InputErrorSource& err) {
    const std::vector<double> numbers = readCountedList(text, 4, where, err);
    std::vector<ColorPoint> points;
    for (std::size_t i = 0; i < numbers.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            requireUnit(numbers[i + 1 + c], i / 4, where, err);
        }
        points.push_back({numbers[i], {numbers[i + 1], numbers[i + 2], numbers[i + 3]}});
    }
    return sortedKeepingLast(std::move(points));
}

// An optional single number in [low, high] (vtkVolumeProperty's clamp range); `fallback` when
// the attribute is absent.
double readScalar(const Attributes& attributes, std::string_view key, double fallback, double low,
                  double high, const std::string& where, const InputErrorSource& err) {
    const std::string* text = findAttribute(attributes, key);
    if (text == nullptr) {
        return fallback;
    }
    const std::string at = where + " " + std::string(key);
    const std::vector<double> numbers = readNumbers(*text, at, err);
    if (numbers.size() != 1 || numbers.front() < low || numbers.front() > high) {
        std::string expected = "one number from ";
        appendNumber(expected, low);
        expected.append(" to ");
        appendNumber(expected, high);
        err.fail(at, expected, quoteFound(*text));
    }
    return numbers.front();
}

SlicerShading readShading(const Attributes& attributes, const std::string& where,
                          const InputErrorSource& err) {
    const SlicerShading defaults;
    SlicerShading shading;
    const double shade = readScalar(attributes, "shade", defaults.shade ? 1 : 0, 0, 1, where, err);
    if (shade != 0.0 && shade != 1.0) {
        err.fail(where + " shade", "0 or 1", std::to_string(shade));
    }
    shading.shade = shade == 1.0;
    shading.ambient = readScalar(attributes, "ambient", defaults.ambient, 0, 1, where, err);
    shading.diffuse = readScalar(attributes, "diffuse", defaults.diffuse, 0, 1, where, err);
    shading.specular = readScalar(attributes, "specular", defaults.specular, 0, 1, where, err);
    shading.specularPower =
        readScalar(attributes, "specularPower", defaults.specularPower, 0, 128, where, err);
    return shading;
}

SlicerVolumeProperty readVolumeProperty(const RawElement& element, const InputErrorSource& err) {
    const std::string line = "line " + std::to_string(element.line);
    const std::string* name = findAttribute(element.attributes, "name");
    if (name == nullptr) {
        err.fail(line, "a VolumeProperty with a name attribute", "none");
    }
    const std::string where = line + ": VolumeProperty " + quoteFound(*name);
    const auto required = [&](std::string_view key) -> const std::string& {
        const std::string* value = findAttribute(element.attributes, key);
        if (value == nullptr) {
            err.fail(where, "a " + std::string(key) + " attribute", "none");
        }
        return *value;
    };
    SlicerVolumeProperty preset;
    preset.name = *name;
    preset.scalarOpacity = readPiecewise(required("scalarOpacity"), where + " scalarOpacity", err);
    preset.colorTransfer = readColors(required("colorTransfer"), where + " colorTransfer", err);
    if (const std::string* gradient = findAttribute(element.attributes, "gradientOpacity")) {
        preset.gradientOpacity = readPiecewise(*gradient, where + " gradientOpacity", err);
    }
    preset.shading = readShading(element.attributes, where, err);
    if (const std::string* values = findAttribute(element.attributes, "voxscopeValues")) {
        if (*values != "data" && *values != "fraction") {
            err.fail(where + " voxscopeValues", "data or fraction", quoteFound(*values));
        }
        preset.values = *values == "data" ? PresetValues::Data : PresetValues::FractionOfDomain;
    }
    return preset;
}

// The function's value at x: linear between the surrounding points, the end values outside.
template <class Point, class Value>
Value sampleAt(const std::vector<Point>& points, double x, Value (*valueOf)(const Point&)) {
    const auto after = std::upper_bound(points.begin(), points.end(), x,
                                        [](double value, const Point& p) { return value < p.x; });
    if (after == points.begin()) {
        return valueOf(points.front());
    }
    if (after == points.end()) {
        return valueOf(points.back());
    }
    const Point& left = *(after - 1);
    const double t = (x - left.x) / (after->x - left.x);
    Value value = valueOf(left);
    const Value right = valueOf(*after);
    for (std::size_t c = 0; c < value.size(); ++c) {
        value[c] = std::lerp(value[c], right[c], t);
    }
    return value;
}

std::array<double, 1> opacityOf(const PiecewisePoint& point) { return {point.y}; }
std::array<double, 3> colorOf(const ColorPoint& point) { return point.rgb; }

}  // namespace

std::vector<SlicerVolumeProperty> parseSlicerPresets(std::string_view xml,
                                                     std::string_view sourceName) {
    const InputErrorSource err(sourceName);
    std::vector<SlicerVolumeProperty> presets;
    for (const RawElement& element : parseXml(xml, err)) {
        presets.push_back(readVolumeProperty(element, err));
    }
    return presets;
}

std::vector<SlicerVolumeProperty> readSlicerPresets(const std::filesystem::path& path) {
    return parseSlicerPresets(readWholeFile(path, kMaxPresetFileBytes), path.string());
}

const SlicerVolumeProperty& selectSlicerPreset(const std::vector<SlicerVolumeProperty>& presets,
                                               std::string_view presetName,
                                               std::string_view sourceName) {
    if (presets.empty()) {
        InputErrorSource(sourceName).fail("", "a presets.xml with VolumeProperty elements", "none");
    }
    if (presetName.empty()) {
        return presets.front();
    }
    std::string names;
    for (const SlicerVolumeProperty& preset : presets) {
        if (preset.name == presetName) {
            return preset;
        }
        names.append(names.empty() ? "" : ", ").append(preset.name);
    }
    InputErrorSource(sourceName)
        .fail("--preset", "one of the presets the file holds (" + names + ")",
              quoteFound(presetName));
}

SlicerVolumeProperty readSlicerPreset(const std::filesystem::path& path,
                                      std::string_view presetName) {
    const std::vector<SlicerVolumeProperty> presets = readSlicerPresets(path);
    return selectSlicerPreset(presets, presetName, path.string());
}

TransferFunction sampleSlicerPreset(const SlicerVolumeProperty& preset, ValueDomain domain,
                                    const DataUnits& units) {
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        const double stored = double(domain.low) + (double(domain.high) - double(domain.low)) * i /
                                                       double(kTransferEntryCount - 1);
        const double x = preset.values == PresetValues::FractionOfDomain
                             ? i / double(kTransferEntryCount - 1)
                             : units.value(stored);
        const auto rgb = sampleAt(preset.colorTransfer, x, colorOf);
        const auto alpha = sampleAt(preset.scalarOpacity, x, opacityOf);
        function.setEntry(i, {float(rgb[0]), float(rgb[1]), float(rgb[2]), float(alpha[0])});
    }
    return function;
}

GradientOpacity slicerGradientOpacity(const SlicerVolumeProperty& preset) {
    if (preset.gradientOpacity.empty()) {
        return GradientOpacity();
    }
    std::vector<glm::dvec2> points;
    for (const PiecewisePoint& point : preset.gradientOpacity) {
        points.emplace_back(point.x, point.y);
    }
    return GradientOpacity::fromPoints(std::move(points));
}

}  // namespace voxscope::core
