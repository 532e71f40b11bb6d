#include "core/base/input_error.h"

#include <cstdio>

namespace voxscope::core {

std::string quoteFound(std::string_view text) {
    constexpr std::size_t kShown = 48;
    std::string shown = "'";
    for (const char c : text.substr(0, kShown)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            shown += c;
        } else {
            char escaped[5];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", unsigned(byte));
            shown += escaped;
        }
    }
    if (text.size() > kShown) {
        shown += "...";
    }
    return shown + "'";
}

}  // namespace voxscope::core
