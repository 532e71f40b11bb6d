#pragma once

#include <span>
#include <string>
#include <string_view>

namespace voxscope::render {

/// The text of a shader file from shaders/, with each `#include "name"` line replaced by that
/// file's text (recursively; GLSL has no includes of its own). The files are embedded in the
/// binary; when the environment variable VOXSCOPE_SHADER_DIR names a folder, they are read
/// from there instead, so a shader can be edited without rebuilding.
/// Throws core::InputError for an unknown file or an include cycle.
std::string shaderSource(std::string_view name);

namespace detail {
struct EmbeddedShader {
    std::string_view name;
    std::string_view text;
};
/// Generated at build time by cmake/embed_shaders.cmake.
std::span<const EmbeddedShader> embeddedShaders();
}  // namespace detail

}  // namespace voxscope::render
