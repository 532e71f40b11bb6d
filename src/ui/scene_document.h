#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "core/scene.h"
#include "core/scene_io.h"

namespace voxscope::ui {

/// The open scene: the node tree, the selection, the undo stack and the file it came from.
/// Every edit goes through here as an undoable command, and every view listens to its signals.
class SceneDocument : public QObject {
    Q_OBJECT

public:
    explicit SceneDocument(QObject* parent = nullptr);

    const core::Scene& scene() const { return m_scene; }
    core::NodeId selected() const { return m_selected; }
    QUndoStack& undoStack() { return m_undoStack; }
    const QString& filePath() const { return m_filePath; }
    bool isModified() const { return !m_undoStack.isClean(); }

    void select(core::NodeId id);

    /// Undoable edits. `text` names the command in the Edit menu.
    core::NodeId addNode(core::NodeKind kind, const QString& name,
                         const core::Transform& transform = {});
    void removeNode(core::NodeId id);
    core::NodeId duplicateNode(core::NodeId id);
    /// mergeKey != 0: successive edits with the same key merge into one undo step (a drag).
    void setTransform(core::NodeId id, const core::Transform& transform, int mergeKey = 0);
    void setMaterial(core::NodeId id, const core::Material& material, int mergeKey = 0);
    void rename(core::NodeId id, const QString& name);
    bool reparent(core::NodeId id, core::NodeId newParent, int index);

    /// File > New: an empty scene, no undo history.
    void clear();
    /// Throws core::InputError; the current scene is kept on failure.
    void load(const QString& path, std::vector<core::ViewCamera>* views);
    /// Throws core::InputError; a failed save keeps the old file and the modified state.
    void save(const QString& path, const std::vector<core::ViewCamera>& views);

    /// For the undo commands only: replaces the scene wholesale.
    void restore(const core::Scene& scene);

signals:
    void sceneChanged();
    void selectionChanged(core::NodeId id);
    void filePathChanged(const QString& path);

private:
    /// Pushes the command from the current scene to `after`. Build `text` before the call (an
    /// argument that reads `after` could see it already moved into the parameter).
    void apply(const QString& text, core::Scene after, int mergeKey = 0);
    QString nameOf(core::NodeId id) const;  // in the current scene
    void setFilePath(const QString& path);

    core::Scene m_scene;
    core::NodeId m_selected = core::kNoNode;
    QUndoStack m_undoStack;
    QString m_filePath;
};

}  // namespace voxscope::ui
