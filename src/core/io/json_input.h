#pragma once

// For core's readers of JSON files only (nlohmann is private to core).
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/base/input_error.h"

namespace voxscope::core {

/// Parses text as JSON, or refuses it as InputError ("expected <expected>, found text that is
/// not JSON ..."). Every nlohmann exception counts: a number too large for a double throws
/// out_of_range, not parse_error (found by fuzzing: "663e0663e0").
inline nlohmann::json parseJsonOrRefuse(std::string_view text, const InputErrorSource& err,
                                        std::string_view expected) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        err.fail("", expected,
                 "text that is not JSON (error at byte " + std::to_string(e.byte) + ")");
    } catch (const nlohmann::json::exception& e) {
        err.fail("", expected, std::string("text that is not valid JSON: ") + e.what());
    }
}

/// A vector as a JSON array of 3 numbers, and back: anything else throws nlohmann's type_error
/// (the readers turn it into their refusal).
inline nlohmann::json toJson(glm::vec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

inline glm::vec3 vec3From(const nlohmann::json& value) {
    if (!value.is_array() || value.size() != 3) {
        throw nlohmann::json::type_error::create(
            302, "expected an array of 3 numbers, found " + value.dump(), &value);
    }
    return {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
}

}  // namespace voxscope::core
