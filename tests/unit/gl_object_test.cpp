// GPU-free: the GL wrappers' ownership rules hold at compile time, and a default-made wrapper
// needs no context (destroying it calls no GL function, which would crash without one).
#include "render/gl_object.h"

#include <gtest/gtest.h>

#include <type_traits>

namespace voxscope::render {
namespace {

static_assert(!std::is_copy_constructible_v<Texture>);
static_assert(!std::is_copy_assignable_v<Texture>);
static_assert(std::is_nothrow_move_constructible_v<Texture>);
static_assert(std::is_nothrow_move_assignable_v<Program>);
static_assert(sizeof(Buffer) == sizeof(GLuint));

TEST(GlObject, DefaultMadeHoldsZeroAndNeedsNoContext) {
    Texture texture;
    EXPECT_EQ(texture.id(), 0u);
    EXPECT_FALSE(texture);
    Texture moved = std::move(texture);
    EXPECT_EQ(moved.id(), 0u);
}

}  // namespace
}  // namespace voxscope::render
