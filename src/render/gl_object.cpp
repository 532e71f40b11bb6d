#include "render/gl_object.h"

namespace voxscope::render {

namespace {

template <class Object>
Object generate(void (*gen)(GLsizei, GLuint*)) {
    GLuint id = 0;
    gen(1, &id);
    return Object(id);
}

}  // namespace

// glGen* are epoxy function pointers, resolved on first call in the current context.
Buffer createBuffer() { return generate<Buffer>(glGenBuffers); }
VertexArray createVertexArray() { return generate<VertexArray>(glGenVertexArrays); }
Texture createTexture() { return generate<Texture>(glGenTextures); }
Framebuffer createFramebuffer() { return generate<Framebuffer>(glGenFramebuffers); }
Renderbuffer createRenderbuffer() { return generate<Renderbuffer>(glGenRenderbuffers); }

}  // namespace voxscope::render
