#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "core/base/image.h"
#include "core/scene/scene.h"

namespace voxscope::core {

/// A picture of a scene's opaque primitives with its depth buffer.
struct RasterFrame {
    Image colour;  // rgb; alpha 1 where a primitive was drawn, 0 where the background shows
    std::vector<float> depth;  // window depth in [0, 1] as OpenGL stores it; 1 where empty
};

/// The scene's primitives drawn on the CPU as render::SceneRenderer draws them on the GPU
/// (shaders/mesh.frag): the same meshes (makeMesh), a z-buffer, per-pixel two-sided Phong with
/// a white headlight, no culling, triangles clipped at the near plane, and the selected node
/// outlined in kSelectionColour (the 12 edges of its outlineBox, primitive_shape.h)
/// drawn over its own faces. Volumes are left to the ray marcher. It is the picture of
/// the application's views where OpenGL 3.3 is missing, and the reference the GPU's is
/// checked against. Rows from the top, pixel centres at .5, as rayThroughPixel counts them.
RasterFrame rasterizeScene(const Scene& scene, const glm::mat4& view, const glm::mat4& projection,
                           bool orthographic, NodeId selected, int width, int height,
                           glm::vec3 background);

}  // namespace voxscope::core
