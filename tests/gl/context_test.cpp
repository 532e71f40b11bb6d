// Needs a GL context: EGL on Mesa's llvmpipe in CI, any driver elsewhere.
#include <gtest/gtest.h>

#include <array>

#include "render/gl_object.h"
#include "render/headless_context.h"

namespace voxscope::render {
namespace {

TEST(HeadlessContext, GivesAnOpenGl33CoreContext) {
    const HeadlessContext context;
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(context.renderer().empty());
    std::printf("GL %d.%d on %s through EGL %s\n", major, minor, context.renderer().c_str(),
                context.platform().c_str());
}

TEST(HeadlessContext, ClearsAnOffscreenFramebufferAndReadsItBack) {
    const HeadlessContext context;
    const Renderbuffer colour = createRenderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
    const Framebuffer framebuffer = createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    glViewport(0, 0, 4, 4);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    std::array<unsigned char, 4 * 4 * 4> pixels{};
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    // 0.2, 0.4, 0.6 as the nearest bytes.
    EXPECT_EQ(pixels[0], 51);
    EXPECT_EQ(pixels[1], 102);
    EXPECT_EQ(pixels[2], 153);
    EXPECT_EQ(pixels[63], 255);
}

TEST(GlObject, MovingTransfersTheNameAndDeletesOnce) {
    const HeadlessContext context;
    Texture texture = createTexture();
    const GLuint id = texture.id();
    ASSERT_NE(id, 0u);
    glBindTexture(GL_TEXTURE_2D, id);  // a name is a texture once bound
    EXPECT_TRUE(glIsTexture(id));
    Texture moved = std::move(texture);
    EXPECT_EQ(texture.id(), 0u);  // NOLINT(bugprone-use-after-move): checking the moved-from state
    EXPECT_EQ(moved.id(), id);
    moved.reset();
    EXPECT_FALSE(glIsTexture(id));
}

}  // namespace
}  // namespace voxscope::render
