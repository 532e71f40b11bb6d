#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/transform.h"

namespace voxscope::core {

/// What a node draws. Group draws nothing; Volume is the volume node (its box has the volume's
/// normalized extent). The primitives are unit shapes in their local space (primitive_shape.h).
enum class NodeKind { Group, Cube, Sphere, Cylinder, Cone, Torus, Plane, Volume };

const char* nodeKindName(NodeKind kind);
std::optional<NodeKind> nodeKindFromName(std::string_view name);

/// Phong material of a primitive, lit by a white headlight.
struct Material {
    glm::vec3 colour{0.75f, 0.75f, 0.75f};
    float ambient = 0.15f;
    float diffuse = 0.75f;
    float specular = 0.3f;
    float shininess = 32.0f;
    bool operator==(const Material&) const = default;
};

/// The colour of the selection outline, in every renderer.
inline constexpr glm::vec3 kSelectionColour{1.0f, 0.55f, 0.1f};

using NodeId = std::uint32_t;
inline constexpr NodeId kNoNode = 0;

struct SceneNode {
    NodeId id = kNoNode;
    std::string name;
    NodeKind kind = NodeKind::Group;
    Transform transform;  // parentFromLocal
    Material material;
    glm::vec3 boxExtent{1.0f};  // Volume nodes: the volume's normalized extent
    NodeId parent = kNoNode;
    std::vector<NodeId> children;
};

/// A tree of nodes under an implicit root (kNoNode). No Qt: the outliner, the properties dock
/// and the viewports all edit and read this model. Ids are never reused within one scene.
class Scene {
public:
    /// Adds a node as the last child of `parent` (kNoNode: the root) and returns its id.
    NodeId add(NodeKind kind, std::string name, NodeId parent = kNoNode,
               const Transform& transform = {});
    /// Removes the node and its whole subtree.
    void remove(NodeId id);
    /// Moves a node under a new parent to position `index` of its children as they are before
    /// the move (-1: last; so moving a node down among its siblings works too), keeping its
    /// world transform where the new parent's allows it (exactly so without shear). Refuses,
    /// returning false, to move a node under itself or its own descendant.
    bool reparent(NodeId id, NodeId newParent, int index = -1);

    bool contains(NodeId id) const;
    const SceneNode& node(NodeId id) const;
    SceneNode& node(NodeId id);
    /// The root's children, in order.
    const std::vector<NodeId>& topLevel() const { return m_topLevel; }
    const std::vector<NodeId>& childrenOf(NodeId parent) const;
    /// Every node, parents before children, in tree order.
    std::vector<NodeId> depthFirst() const;
    std::size_t size() const { return m_nodes.size(); }
    bool empty() const { return m_nodes.empty(); }

    /// worldFromLocal: the transforms composed from the root down to the node.
    glm::mat4 worldMatrix(NodeId id) const;
    bool isAncestor(NodeId ancestor, NodeId node) const;

private:
    std::vector<NodeId>& siblingsOf(NodeId parent);
    std::vector<SceneNode> m_nodes;  // in insertion order; few nodes, so lookups are linear
    std::vector<NodeId> m_topLevel;
    NodeId m_nextId = 1;
};

/// Transform with the given matrix's translation, rotation and scale (no shear).
Transform decompose(const glm::mat4& matrix);

}  // namespace voxscope::core
