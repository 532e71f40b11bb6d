#pragma once

#include <glm/vec3.hpp>

namespace voxscope::render {

/// Clears the bound framebuffer's colour (opaque) and depth. Needs a current context.
void clearFrame(glm::vec3 colour);
/// Waits until the GPU has finished every command so far (for honest frame times).
void waitForGpu();

}  // namespace voxscope::render
