#include "core/io/scene_io.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/json_input.h"
#include "core/io/render_settings_json.h"
#include "core/io/transfer_function_io.h"

namespace voxscope::core {

namespace {

using Json = nlohmann::json;

constexpr std::string_view kFormat = "voxscope-scene";
constexpr int kVersion = 1;
constexpr std::uintmax_t kMaxSceneBytes = 64 * 1024 * 1024;

Json nodeToJson(const Scene& scene, NodeId id) {
    const SceneNode& node = scene.node(id);
    const Transform& t = node.transform;
    const Material& m = node.material;
    Json json = {
        {"name", node.name},
        {"kind", nodeKindName(node.kind)},
        {"transform",
         {{"translation", toJson(t.translation)},
          {"rotation", Json::array({t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z})},
          {"scale", toJson(t.scale)}}},
        {"material",
         {{"colour", toJson(m.colour)},
          {"ambient", m.ambient},
          {"diffuse", m.diffuse},
          {"specular", m.specular},
          {"shininess", m.shininess}}},
        {"children", Json::array()},
    };
    if (node.kind == NodeKind::Volume) {
        json["extent"] = toJson(node.boxExtent);
    }
    for (const NodeId child : node.children) {
        json["children"].push_back(nodeToJson(scene, child));
    }
    return json;
}

Json viewToJson(const ViewCamera& view) {
    const OrbitCamera& o = view.orbit;
    return {{"kind", viewKindName(view.kind)},
            {"azimuth", o.azimuthDeg},
            {"elevation", o.elevationDeg},
            {"distance", o.distance},
            {"fov", o.fovDeg},
            {"ortho_height", o.orthoHeight},
            {"target", toJson(o.target)}};
}

void requireFinite(glm::vec3 v, const char* what) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        throw Json::other_error::create(501, std::string(what) + " must be finite", nullptr);
    }
}

void addNodeFromJson(Scene& scene, const Json& json, NodeId parent) {
    const std::string kindName = json.at("kind").get<std::string>();
    const auto kind = nodeKindFromName(kindName);
    if (!kind) {
        throw Json::other_error::create(501, "unknown node kind '" + kindName + "'", &json);
    }
    Transform transform;
    const Json& t = json.at("transform");
    transform.translation = vec3From(t.at("translation"));
    const Json& q = t.at("rotation");
    if (!q.is_array() || q.size() != 4) {
        throw Json::other_error::create(501, "rotation must be 4 numbers w, x, y, z", &q);
    }
    transform.rotation =
        glm::quat(q[0].get<float>(), q[1].get<float>(), q[2].get<float>(), q[3].get<float>());
    // Renormalise only a hand-edited rotation, so that a saved one reads back bit for bit.
    const float length = glm::length(transform.rotation);
    if (!(length > 0.0f)) {
        throw Json::other_error::create(501, "rotation must not be zero", &q);
    }
    if (std::abs(length - 1.0f) > 1e-5f) {
        transform.rotation = transform.rotation / length;
    }
    transform.scale = vec3From(t.at("scale"));
    requireFinite(transform.translation, "translation");
    requireFinite(transform.scale, "scale");
    const NodeId id = scene.add(*kind, json.at("name").get<std::string>(), parent, transform);
    SceneNode& node = scene.node(id);
    if (json.contains("material")) {
        const Json& m = json.at("material");
        node.material.colour = glm::clamp(vec3From(m.at("colour")), 0.0f, 1.0f);
        node.material.ambient = m.at("ambient").get<float>();
        node.material.diffuse = m.at("diffuse").get<float>();
        node.material.specular = m.at("specular").get<float>();
        node.material.shininess = m.at("shininess").get<float>();
    }
    if (json.contains("extent")) {
        node.boxExtent = vec3From(json.at("extent"));
    }
    for (const Json& child : json.value("children", Json::array())) {
        addNodeFromJson(scene, child, id);
    }
}

ViewCamera viewFromJson(const Json& json) {
    const std::string kindName = json.at("kind").get<std::string>();
    for (const ViewKind kind :
         {ViewKind::Perspective, ViewKind::Top, ViewKind::Front, ViewKind::Side}) {
        if (kindName == viewKindName(kind)) {
            ViewCamera view = ViewCamera::standard(kind);
            view.orbit.azimuthDeg = json.at("azimuth").get<float>();
            view.orbit.elevationDeg = json.at("elevation").get<float>();
            view.orbit.distance = json.at("distance").get<float>();
            view.orbit.fovDeg = json.at("fov").get<float>();
            view.orbit.orthoHeight = json.at("ortho_height").get<float>();
            view.orbit.target = vec3From(json.at("target"));
            return view;
        }
    }
    throw Json::other_error::create(501, "unknown view kind '" + kindName + "'", &json);
}

Json slicesToJson(const SliceState& slices) {
    Json views = Json::array();
    for (const SliceViewChoice& view : slices.views) {
        Json json = {{"axis", view.axis ? Json(sliceAxisName(*view.axis)) : Json(nullptr)}};
        if (view.positionMm) {
            json["position"] = *view.positionMm;  // mm along the plane's normal
        }
        views.push_back(json);
    }
    Json json = {{"through_transfer_function", slices.display.throughTransferFunction},
                 {"views", views}};
    if (slices.display.window) {
        json["window"] = slices.display.window->width;  // data units
        json["level"] = slices.display.window->level;
    }
    if (slices.crosshair) {
        json["crosshair"] = {slices.crosshair->x, slices.crosshair->y, slices.crosshair->z};
    }
    return json;
}

// Scenes written before the slice views have none of it: every view shows the scene.
SliceState slicesFromJson(const Json& json, const InputErrorSource& err) {
    SliceState slices;
    slices.display.throughTransferFunction = json.value("through_transfer_function", false);
    if (json.contains("window")) {
        const double width = json.at("window").get<double>();
        if (!(width > 0.0) || !std::isfinite(width)) {
            err.fail("volume slices window", "a positive width", json.at("window").dump());
        }
        slices.display.window = WindowLevel{width, json.at("level").get<double>()};
    }
    if (json.contains("crosshair")) {
        const Json& c = json.at("crosshair");
        slices.crosshair =
            glm::dvec3(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>());
    }
    const Json& views = json.value("views", Json::array());
    for (std::size_t i = 0; i < std::min(views.size(), slices.views.size()); ++i) {
        const Json& axis = views[i].at("axis");
        if (!axis.is_null()) {
            const std::string name = axis.get<std::string>();
            slices.views[i].axis = sliceAxisNamed(name);
            if (!slices.views[i].axis) {
                err.fail("volume slices axis", "axial, coronal, sagittal, i, j or k",
                         quoteFound(name));
            }
        }
        if (views[i].contains("position")) {
            slices.views[i].positionMm = views[i].at("position").get<double>();
        }
    }
    return slices;
}

Json peaksToJson(const TransferPeaks& peaks) {
    Json json = Json::array();
    for (const TransferPeak& peak : peaks) {
        const glm::vec4& c = peak.colour;
        json.push_back({{"centre", peak.centre},  // data units
                        {"width", peak.width},    // standard deviation, data units
                        {"colour", Json::array({c.r, c.g, c.b, c.a})}});
    }
    return json;
}

// Scenes written before peaks were objects have none: their peaks are in the entries.
TransferPeaks peaksFromJson(const Json& json, const InputErrorSource& err) {
    TransferPeaks peaks;
    for (const Json& item : json) {
        TransferPeak peak;
        peak.centre = item.at("centre").get<double>();
        peak.width = item.at("width").get<double>();
        if (!std::isfinite(peak.centre) || !(peak.width > 0.0) || !std::isfinite(peak.width)) {
            err.fail("volume transfer_peaks", "a finite centre and a positive width", item.dump());
        }
        const Json& colour = item.at("colour");
        for (int c = 0; c < 4; ++c) {
            const float value = colour.at(c).get<float>();
            if (!(value >= 0.0f && value <= 1.0f)) {
                err.fail("volume transfer_peaks colour", "components in [0, 1]", colour.dump());
            }
            peak.colour[c] = value;
        }
        peaks.push_back(peak);
    }
    return peaks;
}

}  // namespace

std::string formatScene(const SceneFileContents& contents) {
    Json nodes = Json::array();
    for (const NodeId id : contents.scene.topLevel()) {
        nodes.push_back(nodeToJson(contents.scene, id));
    }
    Json views = Json::array();
    for (const ViewCamera& view : contents.views) {
        views.push_back(viewToJson(view));
    }
    Json json = {{"format", kFormat}, {"version", kVersion}, {"nodes", nodes}, {"views", views}};
    if (contents.volume) {
        // The transfer function as the ParaView preset its own files hold (contracts section 2),
        // with x in data units over its range where one was set (section 5).
        const std::optional<DataRange>& range = contents.volume->transferRange;
        json["volume"] = {{"source", contents.volume->source},
                          {"transfer_function", Json::parse(formatTransferFunction(
                                                    contents.volume->transferFunction, "scene",
                                                    range.value_or(DataRange{})))},
                          {"settings", settingsToJson(contents.volume->settings)}};
        if (range) {
            json["volume"]["transfer_range"] = {range->low, range->high};
        }
        if (!contents.volume->series.empty()) {
            json["volume"]["series"] = contents.volume->series;
        }
        json["volume"]["slices"] = slicesToJson(contents.volume->slices);
        if (!contents.volume->transferPeaks.empty()) {
            json["volume"]["transfer_peaks"] = peaksToJson(contents.volume->transferPeaks);
        }
    }
    return json.dump(2) + "\n";
}

SceneFileContents parseScene(std::string_view text, std::string_view sourceName) {
    const InputErrorSource err(sourceName);
    const Json json = parseJsonOrRefuse(text, err, "a JSON scene file");
    // Checked by hand, not with json.value(): that throws type_error for a "version" that is
    // not a number (found by fuzzing), outside the refusals below.
    const auto format = json.is_object() ? json.find("format") : json.end();
    if (!json.is_object() || format == json.end() || *format != kFormat) {
        err.fail("", "a Voxscope scene (\"format\": \"voxscope-scene\")", "something else");
    }
    const auto version = json.find("version");
    if (version == json.end() || !version->is_number_integer() || *version != kVersion) {
        err.fail("", "scene format version 1",
                 version == json.end() ? std::string("none") : version->dump());
    }
    SceneFileContents contents;
    try {
        for (const Json& node : json.at("nodes")) {
            addNodeFromJson(contents.scene, node, kNoNode);
        }
        for (const Json& view : json.value("views", Json::array())) {
            contents.views.push_back(viewFromJson(view));
        }
        if (json.contains("volume")) {
            const Json& volume = json.at("volume");
            VolumeState state;
            state.source = volume.at("source").get<std::string>();
            // With a range the x values are data units, and they are the range.
            const bool ranged = volume.contains("transfer_range");
            const NamedTransferFunction read =
                parseTransferFunction(volume.at("transfer_function").dump(), sourceName, {},
                                      ranged ? PresetX::DataUnits : PresetX::Stretched);
            state.transferFunction = read.function;
            if (ranged) {
                state.transferRange = read.fileRange;
            }
            state.settings = settingsFromJson(volume.at("settings"), err);
            state.series = volume.value("series", std::string());
            if (volume.contains("slices")) {
                state.slices = slicesFromJson(volume.at("slices"), err);
            }
            if (volume.contains("transfer_peaks")) {
                state.transferPeaks = peaksFromJson(volume.at("transfer_peaks"), err);
            }
            contents.volume = std::move(state);
        }
    } catch (const Json::exception& e) {
        // nlohmann's messages start with "[json.exception.type_error.302] "; keep what follows.
        const std::string what = e.what();
        const std::size_t bracket = what.find("] ");
        err.fail("", "a valid scene",
                 bracket == std::string::npos ? what : what.substr(bracket + 2));
    }
    return contents;
}

SceneFileContents readScene(const std::filesystem::path& path) {
    return parseScene(readWholeFile(path, kMaxSceneBytes), path.string());
}

void writeScene(const std::filesystem::path& path, const SceneFileContents& contents) {
    writeFileAtomically(path, formatScene(contents));
}

}  // namespace voxscope::core
