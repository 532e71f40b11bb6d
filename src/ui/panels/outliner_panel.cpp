#include "ui/panels/outliner_panel.h"

#include <QDropEvent>
#include <QHeaderView>

#include "ui/document/scene_document.h"

namespace voxscope::ui {

namespace {

constexpr int kNodeIdRole = Qt::UserRole + 1;

core::NodeId nodeOf(const QTreeWidgetItem* item) {
    return item ? item->data(0, kNodeIdRole).toUInt() : core::kNoNode;
}

}  // namespace

OutlinerPanel::OutlinerPanel(SceneDocument& document, QWidget* parent)
    : QTreeWidget(parent), m_document(document) {
    setHeaderLabels({tr("Node"), tr("Kind")});
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setDragDropMode(QAbstractItemView::InternalMove);
    setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    connect(&m_document, &SceneDocument::sceneChanged, this, &OutlinerPanel::rebuild);
    connect(&m_document, &SceneDocument::selectionChanged, this, &OutlinerPanel::showSelection);
    connect(this, &QTreeWidget::itemSelectionChanged, this, [this] {
        if (!m_rebuilding) {
            const auto items = selectedItems();
            m_document.select(items.isEmpty() ? core::kNoNode : nodeOf(items.front()));
        }
    });
    connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        if (!m_rebuilding && column == 0) {
            m_document.rename(nodeOf(item), item->text(0));
        }
    });
    rebuild();
}

QTreeWidgetItem* OutlinerPanel::makeItem(core::NodeId id) {
    const core::SceneNode& node = m_document.scene().node(id);
    auto* item =
        new QTreeWidgetItem({QString::fromStdString(node.name), core::nodeKindName(node.kind)});
    item->setData(0, kNodeIdRole, id);
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsDragEnabled |
                   Qt::ItemIsDropEnabled);
    for (const core::NodeId child : node.children) {
        item->addChild(makeItem(child));
    }
    return item;
}

void OutlinerPanel::rebuild() {
    m_rebuilding = true;
    clear();
    for (const core::NodeId id : m_document.scene().topLevel()) {
        addTopLevelItem(makeItem(id));
    }
    expandAll();
    m_rebuilding = false;
    showSelection(m_document.selected());
}

QTreeWidgetItem* OutlinerPanel::itemFor(core::NodeId id) const {
    for (QTreeWidgetItemIterator it(const_cast<OutlinerPanel*>(this)); *it; ++it) {
        if (nodeOf(*it) == id) {
            return *it;
        }
    }
    return nullptr;
}

void OutlinerPanel::showSelection(core::NodeId id) {
    m_rebuilding = true;
    clearSelection();
    if (QTreeWidgetItem* item = itemFor(id)) {
        item->setSelected(true);
        scrollToItem(item);
    }
    m_rebuilding = false;
}

void OutlinerPanel::dropEvent(QDropEvent* event) {
    const auto dragged = selectedItems();
    if (dragged.isEmpty()) {
        event->ignore();
        return;
    }
    const core::NodeId id = nodeOf(dragged.front());
    QTreeWidgetItem* target = itemAt(event->position().toPoint());
    core::NodeId parent = core::kNoNode;
    int index = -1;
    switch (dropIndicatorPosition()) {
        case QAbstractItemView::OnItem:
            parent = nodeOf(target);
            break;
        case QAbstractItemView::AboveItem:
        case QAbstractItemView::BelowItem: {
            parent = target && target->parent() ? nodeOf(target->parent()) : core::kNoNode;
            const auto& siblings = m_document.scene().childrenOf(parent);
            const auto at = std::find(siblings.begin(), siblings.end(), nodeOf(target));
            index = int(at - siblings.begin()) +
                    (dropIndicatorPosition() == QAbstractItemView::BelowItem ? 1 : 0);
            break;
        }
        case QAbstractItemView::OnViewport:
            break;
    }
    // The document moves the node and the tree is rebuilt from it; Qt must not move the item.
    event->setDropAction(Qt::IgnoreAction);
    event->accept();
    m_document.reparent(id, parent, index);
}

}  // namespace voxscope::ui
