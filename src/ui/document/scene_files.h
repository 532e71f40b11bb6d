#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <vector>

#include "core/scene/view_camera.h"

class QMenu;

namespace voxscope::ui {

class SceneDocument;
class UserMessages;

/// Saving the document as a scene file, the question before unsaved edits are dropped, and the
/// recent-files menu. The window gives it the document, how to read the views' cameras (saved
/// with the scene) and how to warn.
class SceneFiles : public QObject {
    Q_OBJECT

public:
    using CameraQuery = std::function<std::vector<core::ViewCamera>()>;
    /// The file dialogs' filter for scene files.
    static const char* const kFilter;
    /// A scene file (.json), as opposed to a volume file or a DICOM folder.
    static bool isSceneFile(const QString& path);

    SceneFiles(SceneDocument& document, const UserMessages& messages, CameraQuery cameras,
               QObject* parent = nullptr);

    /// To the document's file, or (none yet) to one asked for; false when not saved.
    bool save();
    bool saveAs();
    /// With unsaved edits, asks whether to save them first: true when the caller may go on.
    bool maybeSave();

    /// The menu that lists the recent scene files (filled at once and whenever one is added).
    void setRecentMenu(QMenu* menu);
    void rememberRecent(const QString& path);

signals:
    /// A recent file was chosen from the menu (unsaved edits were dealt with first).
    void recentChosen(const QString& path);

private:
    bool saveTo(const QString& path);
    void rebuildRecentMenu();

    SceneDocument& m_document;
    const UserMessages& m_messages;
    CameraQuery m_cameras;
    QMenu* m_recentMenu = nullptr;
};

}  // namespace voxscope::ui
