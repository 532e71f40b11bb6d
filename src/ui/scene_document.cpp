#include "ui/scene_document.h"

#include <QUndoCommand>

namespace voxscope::ui {

namespace {

// Every edit is a snapshot pair: scenes hold a few dozen small nodes, so copying the whole tree
// is cheap, and undo is then exact whatever the edit was (a deleted subtree comes back whole,
// with its ids).
class SceneCommand : public QUndoCommand {
public:
    SceneCommand(SceneDocument& document, const QString& text, core::Scene before,
                 core::Scene after, int mergeKey)
        : QUndoCommand(text),
          m_document(document),
          m_before(std::move(before)),
          m_after(std::move(after)),
          m_mergeKey(mergeKey) {}

    void undo() override { m_document.restore(m_before); }
    void redo() override { m_document.restore(m_after); }
    int id() const override { return m_mergeKey == 0 ? -1 : m_mergeKey; }
    bool mergeWith(const QUndoCommand* other) override {
        m_after = static_cast<const SceneCommand*>(other)->m_after;
        return true;
    }

private:
    SceneDocument& m_document;
    core::Scene m_before, m_after;
    int m_mergeKey;
};

}  // namespace

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {}

void SceneDocument::select(core::NodeId id) {
    const core::NodeId valid = (id != core::kNoNode && m_scene.contains(id)) ? id : core::kNoNode;
    if (valid != m_selected) {
        m_selected = valid;
        emit selectionChanged(m_selected);
    }
}

QString SceneDocument::nameOf(core::NodeId id) const {
    return QString::fromStdString(m_scene.node(id).name);
}

void SceneDocument::apply(const QString& text, core::Scene after, int mergeKey) {
    m_undoStack.push(new SceneCommand(*this, text, m_scene, std::move(after), mergeKey));
}

void SceneDocument::restore(const core::Scene& scene) {
    m_scene = scene;
    // Drop a selection whose node is gone before anyone hears of the new scene, so that no
    // listener looks up a node that no longer exists.
    const bool selectionLost = m_selected != core::kNoNode && !m_scene.contains(m_selected);
    if (selectionLost) {
        m_selected = core::kNoNode;
    }
    emit sceneChanged();
    if (selectionLost) {
        emit selectionChanged(m_selected);
    }
}

core::NodeId SceneDocument::addNode(core::NodeKind kind, const QString& name,
                                    const core::Transform& transform) {
    core::Scene after = m_scene;
    const core::NodeId id = after.add(kind, name.toStdString(), core::kNoNode, transform);
    apply(tr("Add %1").arg(name), std::move(after));
    select(id);
    return id;
}

void SceneDocument::removeNode(core::NodeId id) {
    if (!m_scene.contains(id)) {
        return;
    }
    core::Scene after = m_scene;
    after.remove(id);
    apply(tr("Delete %1").arg(nameOf(id)), std::move(after));
}

core::NodeId SceneDocument::duplicateNode(core::NodeId id) {
    if (!m_scene.contains(id)) {
        return core::kNoNode;
    }
    core::Scene after = m_scene;
    const core::SceneNode original = after.node(id);  // a copy: add() may move the nodes
    const core::NodeId copy =
        after.add(original.kind, original.name + " copy", original.parent, original.transform);
    after.node(copy).material = original.material;
    after.node(copy).boxExtent = original.boxExtent;
    apply(tr("Duplicate %1").arg(QString::fromStdString(original.name)), std::move(after));
    select(copy);
    return copy;
}

void SceneDocument::setTransform(core::NodeId id, const core::Transform& transform, int mergeKey) {
    if (!m_scene.contains(id) || m_scene.node(id).transform == transform) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).transform = transform;
    apply(tr("Move %1").arg(nameOf(id)), std::move(after), mergeKey);
}

void SceneDocument::setMaterial(core::NodeId id, const core::Material& material, int mergeKey) {
    if (!m_scene.contains(id) || m_scene.node(id).material == material) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).material = material;
    apply(tr("Change material of %1").arg(nameOf(id)), std::move(after), mergeKey);
}

void SceneDocument::rename(core::NodeId id, const QString& name) {
    if (!m_scene.contains(id) || name.isEmpty() || m_scene.node(id).name == name.toStdString()) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).name = name.toStdString();
    apply(tr("Rename to %1").arg(name), std::move(after));
}

bool SceneDocument::reparent(core::NodeId id, core::NodeId newParent, int index) {
    core::Scene after = m_scene;
    if (!m_scene.contains(id) || !after.reparent(id, newParent, index)) {
        return false;
    }
    apply(tr("Move %1 in the tree").arg(nameOf(id)), std::move(after));
    return true;
}

void SceneDocument::clear() {
    m_undoStack.clear();
    restore(core::Scene());
    setFilePath({});
}

void SceneDocument::load(const QString& path, std::vector<core::ViewCamera>* views) {
    core::SceneDocument loaded = core::readScene(path.toStdString());
    m_undoStack.clear();
    restore(loaded.scene);
    if (views) {
        *views = std::move(loaded.views);
    }
    setFilePath(path);
}

void SceneDocument::save(const QString& path, const std::vector<core::ViewCamera>& views) {
    core::writeScene(path.toStdString(), {m_scene, views});
    m_undoStack.setClean();
    setFilePath(path);
}

void SceneDocument::setFilePath(const QString& path) {
    m_filePath = path;
    emit filePathChanged(path);
}

}  // namespace voxscope::ui
