#include <QMouseEvent>
#include <QPointF>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "core/scene/scene.h"
#include "ui/document/merge_key.h"
#include "ui/document/scene_document.h"
#include "ui/views/interaction/interactions.h"

namespace voxscope::ui {

namespace {

// The point on the arcball (a unit sphere over the viewport centred on `centre`, `radius`
// pixels) under a widget position, in view space (x right, y up, z towards the eye).
glm::vec3 arcballPoint(QPointF position, QPointF centre, float radius) {
    glm::vec3 p{float(position.x() - centre.x()) / radius,
                float(centre.y() - position.y()) / radius, 0.0f};
    const float lengthSquared = p.x * p.x + p.y * p.y;
    if (lengthSquared <= 1.0f) {
        p.z = std::sqrt(1.0f - lengthSquared);
    } else {
        p /= std::sqrt(lengthSquared);
    }
    return p;
}

// Where the ray under `position` meets the plane through `point` facing the camera.
std::optional<glm::vec3> onViewPlane(const ViewContext& context, QPointF position,
                                     glm::vec3 point) {
    const core::Ray ray = context.view.rayAt(position);
    const core::ViewCamera& camera = context.view.camera();
    const glm::vec3 normal = glm::normalize(camera.orbit.target - camera.eye());
    const float facing = glm::dot(ray.direction, normal);
    if (std::abs(facing) < 1e-6f) {
        return std::nullopt;
    }
    const float t = glm::dot(point - ray.origin, normal) / facing;
    return ray.origin + t * ray.direction;
}

class NodeManipulator final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    void drag(const ViewContext& context, const QMouseEvent& event) override;
    bool release(const ViewContext&, const QMouseEvent&) override;
    void cancel() override { m_drag.reset(); }

private:
    struct Drag {
        core::NodeId node;
        core::Transform start;  // the node's local transform at the press
        glm::mat4 parentWorld;  // worldFromParent
        glm::vec3 pivotWorld;   // the node's origin in the world
        glm::vec3 grabWorld;    // where the press ray met the drag plane
        QPointF pressPosition;
        MergeKey mergeKey;
    };
    void translate(const ViewContext& context, QPointF position) const;
    void rotate(const ViewContext& context, QPointF position) const;

    std::optional<Drag> m_drag;
};

}  // namespace

bool NodeManipulator::press(const ViewContext& context, const QMouseEvent& event) {
    if (event.button() != Qt::LeftButton) {
        return false;
    }
    SceneDocument& document = context.document;
    const auto hit = document.pick(context.view.rayAt(event.position()));
    document.select(hit ? hit->node : core::kNoNode);
    if (hit && (context.tool == Tool::Translate || context.tool == Tool::Rotate)) {
        const core::Scene& scene = document.scene();
        const core::SceneNode& node = scene.node(hit->node);
        Drag drag;
        drag.node = hit->node;
        drag.start = node.transform;
        drag.parentWorld =
            node.parent == core::kNoNode ? glm::mat4(1.0f) : scene.worldMatrix(node.parent);
        drag.pivotWorld = glm::vec3(scene.worldMatrix(hit->node) * glm::vec4(0, 0, 0, 1));
        drag.grabWorld =
            onViewPlane(context, event.position(), drag.pivotWorld).value_or(drag.pivotWorld);
        drag.pressPosition = event.position();
        drag.mergeKey = MergeKey::nodeDrag(hit->node);
        m_drag = drag;
    }
    return true;
}

void NodeManipulator::drag(const ViewContext& context, const QMouseEvent& event) {
    if (!m_drag) {
        return;  // a click that selected: nothing to move
    }
    if (context.tool == Tool::Translate) {
        translate(context, event.position());
    } else if (context.tool == Tool::Rotate) {
        rotate(context, event.position());
    }
}

bool NodeManipulator::release(const ViewContext&, const QMouseEvent&) {
    m_drag.reset();
    return true;
}

void NodeManipulator::translate(const ViewContext& context, QPointF position) const {
    const Drag& drag = *m_drag;
    const auto now = onViewPlane(context, position, drag.pivotWorld);
    if (!now) {
        return;
    }
    const glm::vec3 deltaWorld = *now - drag.grabWorld;
    core::Transform moved = drag.start;
    moved.translation += glm::inverse(glm::mat3(drag.parentWorld)) * deltaWorld;
    context.document.setTransform(drag.node, moved, drag.mergeKey);
}

void NodeManipulator::rotate(const ViewContext& context, QPointF position) const {
    const Drag& drag = *m_drag;
    const QPointF centre = context.view.project(drag.pivotWorld);
    const QSizeF size = context.view.viewSize();
    const float radius = 0.45f * float(std::min(size.width(), size.height()));
    const glm::vec3 from = arcballPoint(drag.pressPosition, centre, radius);
    const glm::vec3 to = arcballPoint(position, centre, radius);
    const glm::vec3 axisView = glm::cross(from, to);
    if (glm::length(axisView) < 1e-6f) {
        return;
    }
    const float angle = std::acos(std::clamp(glm::dot(from, to), -1.0f, 1.0f));
    const glm::mat3 worldFromView = glm::inverse(glm::mat3(context.view.camera().viewMatrix()));
    const glm::quat turnWorld = glm::angleAxis(angle, glm::normalize(worldFromView * axisView));
    // The turn is about the world axis; in the parent's frame that is R^-1 turn R.
    const glm::quat parentRotation = core::decompose(drag.parentWorld).rotation;
    core::Transform turned = drag.start;
    turned.rotation = glm::normalize(glm::inverse(parentRotation) * turnWorld * parentRotation *
                                     drag.start.rotation);
    context.document.setTransform(drag.node, turned, drag.mergeKey);
}

std::unique_ptr<ViewInteraction> makeNodeManipulator() {
    return std::make_unique<NodeManipulator>();
}

}  // namespace voxscope::ui
