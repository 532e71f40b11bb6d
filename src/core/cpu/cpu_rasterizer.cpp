#include "core/cpu/cpu_rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/scene/primitive_shape.h"

namespace voxscope::core {

namespace {

// How far the outline is pulled towards the eye, in window depth, so that it wins over the
// faces whose edges it draws (the GPU uses glPolygonOffset(-1, -1) for the same).
constexpr float kOutlineDepthBias = 2e-5f;

// One mesh per node kind, made once (makeMesh is the GPU's mesh too).
const Mesh& meshOf(NodeKind kind) {
    static const std::array<Mesh, 8> meshes = [] {
        std::array<Mesh, 8> all;
        for (std::size_t k = 0; k < all.size(); ++k) {
            all[k] = makeMesh(NodeKind(k));
        }
        return all;
    }();
    return meshes[std::size_t(kind)];
}

// The unit cube's 12 edges, as pairs of kUnitCubeCorners: a box outline without the faces'
// diagonals.
constexpr std::array<int, 24> kCubeEdges{0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6,
                                         6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7};

// A vertex after the vertex shader: clip position and what mesh.frag is given.
struct ShadedVertex {
    glm::vec4 clip;
    glm::vec3 positionView;
    glm::vec3 normalView;
};

ShadedVertex lerp(const ShadedVertex& a, const ShadedVertex& b, float t) {
    return {a.clip + t * (b.clip - a.clip), a.positionView + t * (b.positionView - a.positionView),
            a.normalView + t * (b.normalView - a.normalView)};
}

// Signed distance to the near clipping plane (z = -w in clip space); >= 0 is kept.
float nearSide(const ShadedVertex& v) { return v.clip.z + v.clip.w; }

// The polygon left of a triangle after the near plane cuts it (Sutherland-Hodgman, one plane):
// 0, 3 or 4 vertices.
std::vector<ShadedVertex> clipToNearPlane(const std::array<ShadedVertex, 3>& triangle) {
    std::vector<ShadedVertex> kept;
    for (std::size_t i = 0; i < 3; ++i) {
        const ShadedVertex& from = triangle[i];
        const ShadedVertex& to = triangle[(i + 1) % 3];
        const float dFrom = nearSide(from), dTo = nearSide(to);
        if (dFrom >= 0.0f) {
            kept.push_back(from);
        }
        if ((dFrom >= 0.0f) != (dTo >= 0.0f)) {
            kept.push_back(lerp(from, to, dFrom / (dFrom - dTo)));
        }
    }
    return kept;
}

// mesh.frag's colour for one fragment.
glm::vec3 phong(const Material& material, glm::vec3 positionView, glm::vec3 normalView,
                bool orthographic) {
    const glm::vec3 toEye =
        orthographic ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::normalize(-positionView);
    glm::vec3 normal = glm::normalize(normalView);
    if (glm::dot(normal, toEye) < 0.0f) {
        normal = -normal;
    }
    const float diffuse = std::max(glm::dot(normal, toEye), 0.0f);
    const float highlight =
        std::pow(std::max(glm::dot(glm::reflect(-toEye, normal), toEye), 0.0f), material.shininess);
    const glm::vec3 lit = material.colour * (material.ambient + material.diffuse * diffuse) +
                          glm::vec3(material.specular * highlight);
    return glm::min(lit, glm::vec3(1.0f));
}

class Rasterizer {
public:
    Rasterizer(RasterFrame& frame, bool orthographic)
        : m_frame(frame),
          m_width(frame.colour.width),
          m_height(frame.colour.height),
          m_orthographic(orthographic) {}

    void triangle(const std::array<ShadedVertex, 3>& corners, const Material& material) {
        const std::vector<ShadedVertex> polygon = clipToNearPlane(corners);
        for (std::size_t i = 2; i < polygon.size(); ++i) {
            fill({polygon[0], polygon[i - 1], polygon[i]}, material);
        }
    }

    void line(ShadedVertex a, ShadedVertex b, glm::vec3 colour) {
        const float dA = nearSide(a), dB = nearSide(b);
        if (dA < 0.0f && dB < 0.0f) {
            return;
        }
        if (dA < 0.0f) {
            a = lerp(a, b, dA / (dA - dB));
        } else if (dB < 0.0f) {
            b = lerp(b, a, dB / (dB - dA));
        }
        const glm::vec3 from = toWindow(a.clip), to = toWindow(b.clip);
        const int steps =
            int(std::ceil(std::max(std::abs(to.x - from.x), std::abs(to.y - from.y))));
        for (int i = 0; i <= steps; ++i) {
            const float t = steps == 0 ? 0.0f : float(i) / float(steps);
            const glm::vec3 p = from + t * (to - from);
            plot(int(std::floor(p.x)), int(std::floor(p.y)), p.z - kOutlineDepthBias, colour);
        }
    }

private:
    // Window x and y in pixels (row 0 at the top) and depth in [0, 1].
    glm::vec3 toWindow(glm::vec4 clip) const {
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        return {(ndc.x + 1.0f) * 0.5f * float(m_width), (1.0f - ndc.y) * 0.5f * float(m_height),
                ndc.z * 0.5f + 0.5f};
    }

    bool depthTest(int column, int row, float depth) {
        if (column < 0 || row < 0 || column >= m_width || row >= m_height || depth < 0.0f) {
            return false;
        }
        float& stored = m_frame.depth[std::size_t(row) * std::size_t(m_width) + column];
        if (depth >= stored) {
            return false;
        }
        stored = depth;
        return true;
    }

    void plot(int column, int row, float depth, glm::vec3 colour) {
        if (depthTest(column, row, depth)) {
            m_frame.colour.at(column, row) = glm::vec4(colour, 1.0f);
        }
    }

    // Edge functions over the triangle's bounding box; attributes interpolated perspective-
    // correctly (weights over w), depth linearly in the window, as OpenGL does.
    void fill(const std::array<ShadedVertex, 3>& v, const Material& material) {
        std::array<glm::vec3, 3> p;
        for (std::size_t i = 0; i < 3; ++i) {
            p[i] = toWindow(v[i].clip);
        }
        const auto edge = [](glm::vec3 a, glm::vec3 b, float x, float y) {
            return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        };
        const float area = edge(p[0], p[1], p[2].x, p[2].y);
        if (area == 0.0f || !std::isfinite(area)) {
            return;
        }
        const int left = std::max(0, int(std::floor(std::min({p[0].x, p[1].x, p[2].x}))));
        const int right = std::min(m_width - 1, int(std::ceil(std::max({p[0].x, p[1].x, p[2].x}))));
        const int top = std::max(0, int(std::floor(std::min({p[0].y, p[1].y, p[2].y}))));
        const int bottom =
            std::min(m_height - 1, int(std::ceil(std::max({p[0].y, p[1].y, p[2].y}))));
        for (int row = top; row <= bottom; ++row) {
            for (int column = left; column <= right; ++column) {
                const float x = float(column) + 0.5f, y = float(row) + 0.5f;
                const glm::vec3 weight{edge(p[1], p[2], x, y) / area, edge(p[2], p[0], x, y) / area,
                                       edge(p[0], p[1], x, y) / area};
                if (weight.x < 0.0f || weight.y < 0.0f || weight.z < 0.0f) {
                    continue;
                }
                const float depth = glm::dot(weight, glm::vec3(p[0].z, p[1].z, p[2].z));
                if (!depthTest(column, row, depth)) {
                    continue;
                }
                const glm::vec3 overW = weight / glm::vec3(v[0].clip.w, v[1].clip.w, v[2].clip.w);
                const glm::vec3 perspective = overW / (overW.x + overW.y + overW.z);
                const glm::vec3 positionView = perspective.x * v[0].positionView +
                                               perspective.y * v[1].positionView +
                                               perspective.z * v[2].positionView;
                const glm::vec3 normalView = perspective.x * v[0].normalView +
                                             perspective.y * v[1].normalView +
                                             perspective.z * v[2].normalView;
                m_frame.colour.at(column, row) =
                    glm::vec4(phong(material, positionView, normalView, m_orthographic), 1.0f);
            }
        }
    }

    RasterFrame& m_frame;
    int m_width;
    int m_height;
    bool m_orthographic;
};

// What the vertex shader (mesh.vert) does to a node's vertex.
struct VertexStage {
    glm::mat4 clipFromLocal;
    glm::mat4 viewFromLocal;
    glm::mat3 normalViewFromLocal;

    VertexStage(const glm::mat4& view, const glm::mat4& projection, const glm::mat4& worldFromLocal)
        : clipFromLocal(projection * view * worldFromLocal),
          viewFromLocal(view * worldFromLocal),
          normalViewFromLocal(glm::transpose(glm::inverse(glm::mat3(viewFromLocal)))) {}

    ShadedVertex operator()(glm::vec3 position, glm::vec3 normal) const {
        return {clipFromLocal * glm::vec4(position, 1.0f),
                glm::vec3(viewFromLocal * glm::vec4(position, 1.0f)), normalViewFromLocal * normal};
    }
};

void drawFaces(Rasterizer& rasterizer, const SceneNode& node, const VertexStage& stage) {
    const Mesh& mesh = meshOf(node.kind);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        std::array<ShadedVertex, 3> corners;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t index = mesh.indices[i + k];
            corners[k] = stage(mesh.positions[index], mesh.normals[index]);
        }
        rasterizer.triangle(corners, node.material);
    }
}

void drawOutline(Rasterizer& rasterizer, const SceneNode& node, const glm::mat4& view,
                 const glm::mat4& projection, const glm::mat4& worldFromLocal) {
    if (node.kind == NodeKind::Group) {
        return;
    }
    const glm::mat4 boxScale = glm::scale(glm::mat4(1.0f), outlineBox(node.kind, node.boxExtent));
    const VertexStage stage(view, projection, worldFromLocal * boxScale);
    for (std::size_t i = 0; i < kCubeEdges.size(); i += 2) {
        rasterizer.line(stage(kUnitCubeCorners[std::size_t(kCubeEdges[i])], {}),
                        stage(kUnitCubeCorners[std::size_t(kCubeEdges[i + 1])], {}),
                        kSelectionColour);
    }
}

}  // namespace

RasterFrame rasterizeScene(const Scene& scene, const glm::mat4& view, const glm::mat4& projection,
                           bool orthographic, NodeId selected, int width, int height,
                           glm::vec3 background) {
    RasterFrame frame{Image(width, height, glm::vec4(background, 0.0f)),
                      std::vector<float>(std::size_t(width) * std::size_t(height), 1.0f)};
    Rasterizer rasterizer(frame, orthographic);
    for (const NodeId id : scene.depthFirst()) {
        const SceneNode& node = scene.node(id);
        if (node.kind != NodeKind::Volume) {  // the ray marcher draws volumes
            drawFaces(rasterizer, node, VertexStage(view, projection, scene.worldMatrix(id)));
        }
    }
    if (selected != kNoNode && scene.contains(selected)) {
        drawOutline(rasterizer, scene.node(selected), view, projection,
                    scene.worldMatrix(selected));
    }
    return frame;
}

}  // namespace voxscope::core
