#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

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

/// The names of a linked program's active uniforms, as GLSL declares them: an array's name
/// without its "[0]". Needs a current context.
std::vector<std::string> activeUniformNames(GLuint program);

namespace detail {
inline void setUniformValue(GLint location, float value) { glUniform1f(location, value); }
inline void setUniformValue(GLint location, int value) { glUniform1i(location, value); }
inline void setUniformValue(GLint location, unsigned value) { glUniform1ui(location, value); }
inline void setUniformValue(GLint location, bool value) { glUniform1i(location, value ? 1 : 0); }
inline void setUniformValue(GLint location, glm::vec2 value) {
    glUniform2f(location, value.x, value.y);
}
inline void setUniformValue(GLint location, glm::vec3 value) {
    glUniform3f(location, value.x, value.y, value.z);
}
inline void setUniformValue(GLint location, glm::vec4 value) {
    glUniform4f(location, value.x, value.y, value.z, value.w);
}
inline void setUniformValue(GLint location, glm::ivec3 value) {
    glUniform3i(location, value.x, value.y, value.z);
}
inline void setUniformValue(GLint location, const glm::mat4& value) {
    glUniformMatrix4fv(location, 1, GL_FALSE, &value[0][0]);
}
// An array of vec4s, four floats each.
inline void setUniformValue(GLint location, std::span<const float> values) {
    glUniform4fv(location, GLsizei(values.size() / 4), values.data());
}
}  // namespace detail

/// One uniform of one program, its location looked up once at link (Magnum's typed shader
/// setters): set() takes only the GLSL type's C++ twin. A uniform the linker removed has
/// location -1, which GL ignores. set() needs the program current.
template <class T>
class Uniform {
public:
    Uniform() = default;
    Uniform(GLuint program, const char* name) : m_location(glGetUniformLocation(program, name)) {}

    void set(const T& value) const { detail::setUniformValue(m_location, value); }
    GLint location() const { return m_location; }

private:
    GLint m_location = -1;
};

}  // namespace voxscope::render
