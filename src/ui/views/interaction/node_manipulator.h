#pragma once

#include <QPointF>
#include <glm/mat4x4.hpp>
#include <optional>

#include "core/scene/scene.h"
#include "ui/document/merge_key.h"
#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// A left click selects what the picture shows there (SceneDocument::pick), or nothing; with
/// the Move or Turn tool a drag that starts on a node moves it in the plane facing the camera,
/// or turns it on an arcball about its origin, one undo step per drag.
class NodeManipulator final : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) override;
    bool move(const ViewContext& context, const QMouseEvent& event) override;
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

}  // namespace voxscope::ui
