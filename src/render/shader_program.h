#pragma once

#include <string_view>

#include "render/gl_object.h"

namespace voxscope::render {

/// Compiles the two shader files (shaderSource) and links them. `defines` (lines such as
/// "#define X 1\n") go right after each file's #version line: variants differ only by those.
/// Needs a current context. Throws core::InputError naming the file, with the full info log.
Program buildProgram(std::string_view vertexFile, std::string_view fragmentFile,
                     std::string_view defines = {});

/// Compiles one compute shader file and links it alone. Needs OpenGL 4.3 (or
/// ARB_compute_shader); throws core::InputError as buildProgram does.
Program buildComputeProgram(std::string_view computeFile, std::string_view defines = {});

}  // namespace voxscope::render
