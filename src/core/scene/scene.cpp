#include "core/scene/scene.h"

#include <algorithm>
#include <array>
#include <functional>

#define GLM_ENABLE_EXPERIMENTAL  // glm::decompose lives in gtx
#include <glm/gtx/matrix_decompose.hpp>

#include "core/base/check.h"

namespace voxscope::core {

namespace {

constexpr std::array<std::pair<NodeKind, const char*>, 8> kKindNames{{
    {NodeKind::Group, "group"},
    {NodeKind::Cube, "cube"},
    {NodeKind::Sphere, "sphere"},
    {NodeKind::Cylinder, "cylinder"},
    {NodeKind::Cone, "cone"},
    {NodeKind::Torus, "torus"},
    {NodeKind::Plane, "plane"},
    {NodeKind::Volume, "volume"},
}};

}  // namespace

const char* nodeKindName(NodeKind kind) {
    for (const auto& [k, name] : kKindNames) {
        if (k == kind) {
            return name;
        }
    }
    return "group";
}

std::optional<NodeKind> nodeKindFromName(std::string_view name) {
    for (const auto& [kind, n] : kKindNames) {
        if (name == n) {
            return kind;
        }
    }
    return std::nullopt;
}

NodeId Scene::add(NodeKind kind, std::string name, NodeId parent, const Transform& transform) {
    VOXSCOPE_CHECK(parent == kNoNode || contains(parent));
    SceneNode node;
    node.id = m_nextId++;
    node.name = std::move(name);
    node.kind = kind;
    node.transform = transform;
    node.parent = parent;
    m_nodes.push_back(std::move(node));
    siblingsOf(parent).push_back(m_nodes.back().id);
    return m_nodes.back().id;
}

void Scene::remove(NodeId id) {
    const SceneNode& doomed = node(id);
    const std::vector<NodeId> children = doomed.children;
    for (const NodeId child : children) {
        remove(child);
    }
    auto& siblings = siblingsOf(node(id).parent);
    siblings.erase(std::find(siblings.begin(), siblings.end(), id));
    m_nodes.erase(std::find_if(m_nodes.begin(), m_nodes.end(),
                               [id](const SceneNode& n) { return n.id == id; }));
}

bool Scene::reparent(NodeId id, NodeId newParent, int index) {
    if (id == newParent || (newParent != kNoNode && isAncestor(id, newParent))) {
        return false;
    }
    const glm::mat4 world = worldMatrix(id);
    auto& oldSiblings = siblingsOf(node(id).parent);
    const auto oldPosition = std::find(oldSiblings.begin(), oldSiblings.end(), id);
    if (node(id).parent == newParent && index > oldPosition - oldSiblings.begin()) {
        --index;  // `index` counted the node itself, which is taken out first
    }
    oldSiblings.erase(oldPosition);
    auto& newSiblings = siblingsOf(newParent);
    const std::size_t at =
        index < 0 ? newSiblings.size() : std::min(std::size_t(index), newSiblings.size());
    newSiblings.insert(newSiblings.begin() + std::ptrdiff_t(at), id);
    SceneNode& moved = node(id);
    moved.parent = newParent;
    const glm::mat4 parentWorld = newParent == kNoNode ? glm::mat4(1.0f) : worldMatrix(newParent);
    moved.transform = decompose(glm::inverse(parentWorld) * world);
    return true;
}

bool Scene::contains(NodeId id) const {
    return std::any_of(m_nodes.begin(), m_nodes.end(),
                       [id](const SceneNode& n) { return n.id == id; });
}

const SceneNode& Scene::node(NodeId id) const {
    const auto found = std::find_if(m_nodes.begin(), m_nodes.end(),
                                    [id](const SceneNode& n) { return n.id == id; });
    VOXSCOPE_CHECK(found != m_nodes.end());
    return *found;
}

SceneNode& Scene::node(NodeId id) {
    return const_cast<SceneNode&>(static_cast<const Scene&>(*this).node(id));
}

const std::vector<NodeId>& Scene::childrenOf(NodeId parent) const {
    return parent == kNoNode ? m_topLevel : node(parent).children;
}

std::vector<NodeId>& Scene::siblingsOf(NodeId parent) {
    return parent == kNoNode ? m_topLevel : node(parent).children;
}

std::vector<NodeId> Scene::depthFirst() const {
    std::vector<NodeId> order;
    const std::function<void(NodeId)> visit = [&](NodeId id) {
        order.push_back(id);
        for (const NodeId child : node(id).children) {
            visit(child);
        }
    };
    for (const NodeId id : m_topLevel) {
        visit(id);
    }
    return order;
}

glm::mat4 Scene::worldMatrix(NodeId id) const {
    glm::mat4 world(1.0f);
    for (NodeId at = id; at != kNoNode; at = node(at).parent) {
        world = node(at).transform.matrix() * world;
    }
    return world;
}

bool Scene::isAncestor(NodeId ancestor, NodeId id) const {
    for (NodeId at = node(id).parent; at != kNoNode; at = node(at).parent) {
        if (at == ancestor) {
            return true;
        }
    }
    return false;
}

Transform decompose(const glm::mat4& matrix) {
    Transform transform;
    glm::vec3 skew;
    glm::vec4 perspective;
    glm::decompose(matrix, transform.scale, transform.rotation, transform.translation, skew,
                   perspective);
    transform.rotation = glm::normalize(transform.rotation);
    return transform;
}

}  // namespace voxscope::core
