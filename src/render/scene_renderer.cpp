#include "render/scene_renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <vector>

#include "core/scene/primitive_shape.h"
#include "render/gl_state_scope.h"
#include "render/shader_program.h"

namespace voxscope::render {

namespace {

constexpr std::array<core::NodeKind, 6> kPrimitives{
    core::NodeKind::Cube, core::NodeKind::Sphere, core::NodeKind::Cylinder,
    core::NodeKind::Cone, core::NodeKind::Torus,  core::NodeKind::Plane};

GLint location(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

}  // namespace

// Interleaved positions and normals (6 floats a vertex) with 32-bit indices.
void SceneRenderer::upload(GpuMesh& gpu, const std::vector<float>& interleaved,
                           const std::vector<std::uint32_t>& indices) {
    gpu.array = createVertexArray();
    gpu.vertices = createBuffer();
    gpu.indices = createBuffer();
    gpu.indexCount = GLsizei(indices.size());
    glBindVertexArray(gpu.array.id());
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)),
                 interleaved.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
}

SceneRenderer::SceneRenderer() : m_program(buildProgram("mesh.vert", "mesh.frag")) {
    for (const core::NodeKind kind : kPrimitives) {
        const core::Mesh mesh = core::makeMesh(kind);
        std::vector<float> interleaved;  // position, normal
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
            interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
        }
        upload(m_meshes[std::size_t(kind)], interleaved, mesh.indices);
    }
    // The unit cube's 12 edges as lines: a box outline without the faces' diagonals.
    const std::vector<float> corners = {-0.5f, -0.5f, -0.5f, 0, 0, 1, 0.5f,  -0.5f, -0.5f, 0, 0, 1,
                                        0.5f,  0.5f,  -0.5f, 0, 0, 1, -0.5f, 0.5f,  -0.5f, 0, 0, 1,
                                        -0.5f, -0.5f, 0.5f,  0, 0, 1, 0.5f,  -0.5f, 0.5f,  0, 0, 1,
                                        0.5f,  0.5f,  0.5f,  0, 0, 1, -0.5f, 0.5f,  0.5f,  0, 0, 1};
    const std::vector<std::uint32_t> edges = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6,
                                              6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7};
    upload(m_boxEdges, corners, edges);
}

void SceneRenderer::drawNode(const core::SceneNode& node, const glm::mat4& worldFromLocal,
                             const glm::mat4& view, const glm::mat4& projection,
                             bool outline) const {
    // A volume is drawn by the ray marcher; selected, every node is outlined by its box's edges.
    const bool volumeBox = node.kind == core::NodeKind::Volume;
    if (volumeBox && !outline) {
        return;
    }
    const GpuMesh& mesh = outline ? m_boxEdges : m_meshes[std::size_t(node.kind)];
    if (node.kind == core::NodeKind::Group || mesh.indexCount == 0) {
        return;  // groups
    }
    const GLuint p = m_program.id();
    const glm::mat4 boxScale = glm::scale(
        glm::mat4(1.0f), outline ? core::outlineBox(node.kind, node.boxExtent) : glm::vec3(1.0f));
    const glm::mat4 viewFromLocal = view * worldFromLocal * boxScale;
    const glm::mat3 normalViewFromLocal = glm::transpose(glm::inverse(glm::mat3(viewFromLocal)));
    glUniformMatrix4fv(location(p, "clipFromLocal"), 1, GL_FALSE,
                       glm::value_ptr(projection * viewFromLocal));
    glUniformMatrix4fv(location(p, "viewFromLocal"), 1, GL_FALSE, glm::value_ptr(viewFromLocal));
    glUniformMatrix3fv(location(p, "normalViewFromLocal"), 1, GL_FALSE,
                       glm::value_ptr(normalViewFromLocal));
    const core::Material& m = node.material;
    const glm::vec3 colour = outline ? core::kSelectionColour : m.colour;
    glUniform3fv(location(p, "colour"), 1, glm::value_ptr(colour));
    glUniform4f(location(p, "phong"), m.ambient, m.diffuse, m.specular, m.shininess);
    glUniform1i(location(p, "flatColour"), outline ? 1 : 0);
    glBindVertexArray(mesh.array.id());
    glDrawElements(outline ? GL_LINES : GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
}

void SceneRenderer::draw(const core::Scene& scene, const glm::mat4& view,
                         const glm::mat4& projection, bool orthographic,
                         core::NodeId selected) const {
    const GlStateScope restoreState;
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);  // planes are open, and a camera may stand inside a shape
    glUseProgram(m_program.id());
    glUniform1i(location(m_program.id(), "orthographic"), orthographic ? 1 : 0);
    for (const core::NodeId id : scene.depthFirst()) {
        drawNode(scene.node(id), scene.worldMatrix(id), view, projection, false);
    }
    if (selected != core::kNoNode && scene.contains(selected)) {
        // The outline: the selected mesh's edges drawn over it, pulled towards the eye.
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        drawNode(scene.node(selected), scene.worldMatrix(selected), view, projection, true);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace voxscope::render
