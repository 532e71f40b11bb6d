#pragma once

// For core's readers of JSON files only (nlohmann is private to core).
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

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

}  // namespace voxscope::core
