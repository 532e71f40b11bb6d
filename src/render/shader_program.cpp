#include "render/shader_program.h"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "render/shader_library.h"

namespace voxscope::render {

namespace {

std::string withDefines(std::string source, std::string_view defines) {
    const std::size_t versionEnd = source.find('\n');
    if (source.starts_with("#version") && versionEnd != std::string::npos) {
        source.insert(versionEnd + 1, defines);
    }
    return source;
}

template <class Get, class GetLog>
std::string infoLog(GLuint id, Get get, GetLog getLog) {
    GLint length = 0;
    get(id, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(std::max(length, 1)), '\0');
    getLog(id, length, nullptr, log.data());
    return log.data();
}

Shader compile(GLenum stage, std::string_view file, std::string_view defines) {
    const std::string source = withDefines(shaderSource(file), defines);
    Shader shader(glCreateShader(stage));
    const char* text = source.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &compiled);
    if (!compiled) {
        throw core::InputError("shader " + std::string(file) +
                               ": expected it to compile, found errors: " +
                               infoLog(shader.id(), glGetShaderiv, glGetShaderInfoLog));
    }
    return shader;
}

Program link(std::initializer_list<GLuint> shaders, const std::string& files) {
    Program program(glCreateProgram());
    for (GLuint shader : shaders) {
        glAttachShader(program.id(), shader);
    }
    glLinkProgram(program.id());
    GLint linked = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
    if (!linked) {
        throw core::InputError("shaders " + files + ": expected them to link, found: " +
                               infoLog(program.id(), glGetProgramiv, glGetProgramInfoLog));
    }
    return program;
}

}  // namespace

Program buildProgram(std::string_view vertexFile, std::string_view fragmentFile,
                     std::string_view defines) {
    const Shader vertex = compile(GL_VERTEX_SHADER, vertexFile, defines);
    const Shader fragment = compile(GL_FRAGMENT_SHADER, fragmentFile, defines);
    return link({vertex.id(), fragment.id()},
                std::string(vertexFile) + " + " + std::string(fragmentFile));
}

std::vector<std::string> activeUniformNames(GLuint program) {
    GLint count = 0;
    GLint longest = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::vector<std::string> names;
    std::vector<char> name(std::size_t(std::max(longest, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, GLuint(i), GLsizei(name.size()), &length, &size, &type,
                           name.data());
        std::string uniform(name.data(), std::size_t(length));
        if (uniform.ends_with("[0]")) {
            uniform.resize(uniform.size() - 3);
        }
        names.push_back(uniform);
    }
    return names;
}

Program buildComputeProgram(std::string_view computeFile, std::string_view defines) {
    const Shader compute = compile(GL_COMPUTE_SHADER, computeFile, defines);
    return link({compute.id()}, std::string(computeFile));
}

}  // namespace voxscope::render
