#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "core/scene/primitive_shape.h"

namespace voxscope::core {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

class MeshBuilder {
public:
    std::uint32_t vertex(glm::vec3 position, glm::vec3 normal) {
        m_mesh.positions.push_back(position);
        m_mesh.normals.push_back(glm::normalize(normal));
        return std::uint32_t(m_mesh.positions.size() - 1);
    }
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        m_mesh.indices.insert(m_mesh.indices.end(), {a, b, c});
    }
    // a, b, c, d counter-clockwise seen from outside.
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        triangle(a, b, c);
        triangle(a, c, d);
    }
    Mesh take() { return std::move(m_mesh); }

private:
    Mesh m_mesh;
};

glm::vec3 ring(float angle, float radius, float y) {
    return {radius * std::cos(angle), y, radius * std::sin(angle)};
}

void addCube(MeshBuilder& b) {
    for (int axis = 0; axis < 3; ++axis) {
        for (const float side : {-1.0f, 1.0f}) {
            glm::vec3 normal(0.0f), u(0.0f), v(0.0f);
            normal[axis] = side;
            u[(axis + 1) % 3] = 0.5f;
            v[(axis + 2) % 3] = 0.5f * side;  // flips with the side so both faces wind outwards
            const glm::vec3 centre = 0.5f * normal;
            b.quad(b.vertex(centre - u - v, normal), b.vertex(centre + u - v, normal),
                   b.vertex(centre + u + v, normal), b.vertex(centre - u + v, normal));
        }
    }
}

// A disc at height y, facing up (+1) or down (-1).
void addDisc(MeshBuilder& b, float y, float facing, int segments) {
    const glm::vec3 normal{0.0f, facing, 0.0f};
    const std::uint32_t centre = b.vertex({0.0f, y, 0.0f}, normal);
    const std::uint32_t first = b.vertex(ring(0.0f, 0.5f, y), normal);
    for (int s = 1; s <= segments; ++s) {
        b.vertex(ring(kTwoPi * float(s) / float(segments), 0.5f, y), normal);
        const std::uint32_t previous = first + std::uint32_t(s - 1), current = previous + 1;
        if (facing > 0.0f) {
            b.triangle(centre, current, previous);
        } else {
            b.triangle(centre, previous, current);
        }
    }
}

void addSphere(MeshBuilder& b, int segments) {
    const int stacks = segments / 2;
    std::vector<std::uint32_t> ids;
    for (int i = 0; i <= stacks; ++i) {
        const float theta = std::numbers::pi_v<float> * float(i) / float(stacks);
        for (int j = 0; j <= segments; ++j) {
            const float phi = kTwoPi * float(j) / float(segments);
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi)};
            ids.push_back(b.vertex(0.5f * n, n));
        }
    }
    const auto id = [&](int i, int j) { return ids[std::size_t(i * (segments + 1) + j)]; };
    // At the poles one edge of each quad has shrunk to a point: emit only its real triangle.
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < segments; ++j) {
            if (i != 0) {
                b.triangle(id(i, j), id(i, j + 1), id(i + 1, j + 1));
            }
            if (i != stacks - 1) {
                b.triangle(id(i, j), id(i + 1, j + 1), id(i + 1, j));
            }
        }
    }
}

// The side of a cylinder or cone: radius r0 at y = -0.5 to r1 at y = 0.5.
void addSide(MeshBuilder& b, float r0, float r1, int segments) {
    const float normalY = r0 - r1;  // the side's slope: (1, r0 - r1) is normal to (r1 - r0, 1)
    for (int s = 0; s < segments; ++s) {
        const float a0 = kTwoPi * float(s) / float(segments);
        const float a1 = kTwoPi * float(s + 1) / float(segments);
        const auto normal = [&](float angle) { return ring(angle, 1.0f, normalY); };
        const std::uint32_t bottom0 = b.vertex(ring(a0, r0, -0.5f), normal(a0));
        const std::uint32_t bottom1 = b.vertex(ring(a1, r0, -0.5f), normal(a1));
        const std::uint32_t top1 = b.vertex(ring(a1, r1, 0.5f), normal(a1));
        const std::uint32_t top0 = b.vertex(ring(a0, r1, 0.5f), normal(a0));
        if (r1 > 0.0f) {
            b.triangle(bottom0, top0, top1);
        }
        b.triangle(bottom0, top1, bottom1);  // a cone's apex edge is a point: one triangle
    }
}

void addTorus(MeshBuilder& b, int segments) {
    const int tube = std::max(8, segments / 2);
    std::vector<std::uint32_t> ids;
    for (int i = 0; i <= segments; ++i) {
        const float theta = kTwoPi * float(i) / float(segments);
        for (int j = 0; j <= tube; ++j) {
            const float phi = kTwoPi * float(j) / float(tube);
            const glm::vec3 n{std::cos(phi) * std::cos(theta), std::sin(phi),
                              std::cos(phi) * std::sin(theta)};
            const glm::vec3 centre{kTorusMajorRadius * std::cos(theta), 0.0f,
                                   kTorusMajorRadius * std::sin(theta)};
            ids.push_back(b.vertex(centre + kTorusMinorRadius * n, n));
        }
    }
    const auto id = [&](int i, int j) { return ids[std::size_t(i * (tube + 1) + j)]; };
    for (int i = 0; i < segments; ++i) {
        for (int j = 0; j < tube; ++j) {
            b.quad(id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
        }
    }
}

void addPlane(MeshBuilder& b) {
    const glm::vec3 up{0.0f, 1.0f, 0.0f};
    b.quad(b.vertex({-0.5f, 0.0f, -0.5f}, up), b.vertex({-0.5f, 0.0f, 0.5f}, up),
           b.vertex({0.5f, 0.0f, 0.5f}, up), b.vertex({0.5f, 0.0f, -0.5f}, up));
}

}  // namespace

Mesh makeMesh(NodeKind kind, int segments) {
    MeshBuilder b;
    switch (kind) {
        case NodeKind::Cube:
            addCube(b);
            break;
        case NodeKind::Sphere:
            addSphere(b, segments);
            break;
        case NodeKind::Cylinder:
            addSide(b, 0.5f, 0.5f, segments);
            addDisc(b, 0.5f, 1.0f, segments);
            addDisc(b, -0.5f, -1.0f, segments);
            break;
        case NodeKind::Cone:
            addSide(b, 0.5f, 0.0f, segments);
            addDisc(b, -0.5f, -1.0f, segments);
            break;
        case NodeKind::Torus:
            addTorus(b, segments);
            break;
        case NodeKind::Plane:
            addPlane(b);
            break;
        case NodeKind::Group:
        case NodeKind::Volume:
            break;
    }
    return b.take();
}

}  // namespace voxscope::core
