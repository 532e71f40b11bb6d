#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace voxscope::render {

/// A move-only owner of one OpenGL object name (Magnum's GL::Buffer pattern). A default-made
/// wrapper holds 0 and needs no context; the named factories need a current context; the
/// destructor deletes only a non-zero name, in the context that is current then.
/// Free is a function that deletes one name: glDeleteProgram, or a wrapper of glDelete*s.
template <void (*Free)(GLuint)>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint id) : m_id(id) {}
    ~GlObject() { reset(); }

    GlObject(GlObject&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    GLuint id() const { return m_id; }
    explicit operator bool() const { return m_id != 0; }

    /// Deletes the object now (needs its context current) and holds 0.
    void reset() {
        if (m_id != 0) {
            Free(m_id);
            m_id = 0;
        }
    }

private:
    GLuint m_id = 0;
};

namespace detail {
inline void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void deleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void deleteShader(GLuint id) { glDeleteShader(id); }
inline void deleteProgram(GLuint id) { glDeleteProgram(id); }
}  // namespace detail

using Buffer = GlObject<detail::deleteBuffer>;
using VertexArray = GlObject<detail::deleteVertexArray>;
using Texture = GlObject<detail::deleteTexture>;
using Framebuffer = GlObject<detail::deleteFramebuffer>;
using Renderbuffer = GlObject<detail::deleteRenderbuffer>;
using Shader = GlObject<detail::deleteShader>;
using Program = GlObject<detail::deleteProgram>;

/// Factories: each needs a current context.
Buffer createBuffer();
VertexArray createVertexArray();
Texture createTexture();
Framebuffer createFramebuffer();
Renderbuffer createRenderbuffer();

}  // namespace voxscope::render
