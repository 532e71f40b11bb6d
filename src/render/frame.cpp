#include "render/frame.h"

#include <epoxy/gl.h>

namespace voxscope::render {

void clearFrame(glm::vec3 colour) {
    glClearColor(colour.r, colour.g, colour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void waitForGpu() { glFinish(); }

}  // namespace voxscope::render
