#pragma once

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "core/scene/scene.h"
#include "render/gl_object.h"

namespace voxscope::render {

/// Draws a scene's primitives as lit meshes, with the selected node outlined. Opaque, with depth
/// test and depth writes, so the volume renderer can read the depth afterwards. One per GL
/// context (vertex arrays are not shared); every method needs that context current.
class SceneRenderer {
public:
    SceneRenderer();

    void draw(const core::Scene& scene, const glm::mat4& view, const glm::mat4& projection,
              bool orthographic, core::NodeId selected) const;

private:
    struct GpuMesh {
        VertexArray array;
        Buffer vertices, indices;
        GLsizei indexCount = 0;
    };
    static void upload(GpuMesh& gpu, const std::vector<float>& interleaved,
                       const std::vector<std::uint32_t>& indices);
    void drawNode(const core::SceneNode& node, const glm::mat4& worldFromLocal,
                  const glm::mat4& view, const glm::mat4& projection, bool outline) const;

    Program m_program;
    std::array<GpuMesh, 8> m_meshes;  // indexed by NodeKind
    GpuMesh m_boxEdges;               // the 12 edges of the unit cube, for box outlines
};

}  // namespace voxscope::render
