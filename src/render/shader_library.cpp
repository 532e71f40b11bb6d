#include "render/shader_library.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"

namespace voxscope::render {

namespace {

constexpr int kMaxIncludeDepth = 8;
constexpr std::uintmax_t kMaxShaderBytes = 1 << 20;

std::string rawShader(std::string_view name) {
    if (const char* folder = std::getenv("VOXSCOPE_SHADER_DIR"); folder && *folder) {
        return core::readWholeFile(std::filesystem::path(folder) / name, kMaxShaderBytes);
    }
    for (const auto& shader : detail::embeddedShaders()) {
        if (shader.name == name) {
            return std::string(shader.text);
        }
    }
    throw core::InputError("shader " + std::string(name) +
                           ": expected one of the files in shaders/, found none of that name");
}

std::string expandIncludes(std::string_view name, int depth) {
    if (depth > kMaxIncludeDepth) {
        throw core::InputError("shader " + std::string(name) +
                               ": expected includes at most 8 deep, found a deeper chain");
    }
    std::istringstream lines(rawShader(name));
    std::string expanded, line;
    constexpr std::string_view kInclude = "#include \"";
    while (std::getline(lines, line)) {
        if (line.starts_with(kInclude) && line.size() > kInclude.size() + 1 && line.back() == '"') {
            const std::string included =
                line.substr(kInclude.size(), line.size() - kInclude.size() - 1);
            expanded += expandIncludes(included, depth + 1);
        } else {
            expanded += line + '\n';
        }
    }
    return expanded;
}

}  // namespace

std::string shaderSource(std::string_view name) { return expandIncludes(name, 0); }

}  // namespace voxscope::render
