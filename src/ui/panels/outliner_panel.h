#pragma once

#include <QTreeWidget>

#include "core/scene/scene.h"

namespace voxscope::ui {

class SceneDocument;

/// The scene tree: click to select, double-click (or F2) to rename, drag and drop to reparent,
/// Delete to delete. It never edits the tree itself: it asks the document and redraws itself
/// from the document's signals.
class OutlinerPanel : public QTreeWidget {
    Q_OBJECT

public:
    explicit OutlinerPanel(SceneDocument& document, QWidget* parent = nullptr);

    /// The item showing a node, or nullptr.
    QTreeWidgetItem* itemFor(core::NodeId id) const;

protected:
    void dropEvent(QDropEvent* event) override;

private:
    void rebuild();
    void showSelection(core::NodeId id);
    QTreeWidgetItem* makeItem(core::NodeId id);

    SceneDocument& m_document;
    bool m_rebuilding = false;
};

}  // namespace voxscope::ui
