#include "ui/document/scene_files.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "core/base/input_error.h"
#include "ui/document/scene_document.h"
#include "ui/shell/user_messages.h"

namespace voxscope::ui {

namespace {

constexpr int kMaxRecentFiles = 8;

}  // namespace

const char* const SceneFiles::kFilter = "Voxscope scenes (*.json);;All files (*)";

SceneFiles::SceneFiles(SceneDocument& document, const UserMessages& messages, CameraQuery cameras,
                       QObject* parent)
    : QObject(parent), m_document(document), m_messages(messages), m_cameras(std::move(cameras)) {}

bool SceneFiles::save() {
    if (m_document.filePath().isEmpty()) {
        return saveAs();
    }
    return saveTo(m_document.filePath());
}

bool SceneFiles::saveAs() {
    QString path = QFileDialog::getSaveFileName(m_messages.parent(), tr("Save scene"),
                                                m_document.filePath(), tr(kFilter));
    if (path.isEmpty()) {
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += ".json";
    }
    return saveTo(path);
}

bool SceneFiles::saveTo(const QString& path) {
    try {
        m_document.save(path, m_cameras());
    } catch (const core::InputError& e) {
        QMessageBox::warning(m_messages.parent(), tr("Cannot save scene"),
                             QString::fromStdString(e.what()));
        return false;
    }
    rememberRecent(path);
    return true;
}

bool SceneFiles::maybeSave() {
    if (!m_document.isModified()) {
        return true;
    }
    const auto answer = QMessageBox::question(
        m_messages.parent(), tr("Unsaved changes"),
        tr("The scene has unsaved changes. Save them first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        return save();
    }
    return answer == QMessageBox::Discard;
}

void SceneFiles::setRecentMenu(QMenu* menu) {
    m_recentMenu = menu;
    rebuildRecentMenu();
}

void SceneFiles::rememberRecent(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value("recentFiles").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecentFiles) {
        recent.removeLast();
    }
    settings.setValue("recentFiles", recent);
    rebuildRecentMenu();
}

bool SceneFiles::isSceneFile(const QString& path) {
    return path.endsWith(".json", Qt::CaseInsensitive);
}

void SceneFiles::rebuildRecentMenu() {
    if (!m_recentMenu) {
        return;
    }
    m_recentMenu->clear();
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    for (const QString& path : recent) {
        // A folder (a DICOM series) shows as one; opening a volume keeps the scene, so only a
        // scene asks about unsaved changes first.
        const QFileInfo file(path);
        const QString name = file.isDir() ? file.fileName() + "/" : file.fileName();
        m_recentMenu->addAction(name, this, [this, path] {
            if (!isSceneFile(path) || maybeSave()) {
                emit recentChosen(path);
            }
        });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

}  // namespace voxscope::ui
