#pragma once

#include <QMainWindow>
#include <array>

#include "core/scene.h"
#include "ui/gpu_share.h"
#include "ui/scene_document.h"
#include "ui/viewport_widget.h"

class QActionGroup;
class QLabel;
class QMenu;
class QProgressDialog;

namespace voxscope::ui {

class OutlinerPanel;
class PropertiesPanel;
class RenderSettingsPanel;
class TransferFunctionPanel;
class SceneDocument;
class VolumeLoader;

/// The modelling application's window: four viewports (perspective, top, front, side) or one
/// large one, the scene outliner and the properties docks, menus, a toolbar and a status bar.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    MainWindow();
    ~MainWindow() override;

    SceneDocument& document() { return *m_document; }
    ViewportWidget* viewport(int index) const { return m_viewports[index]; }
    OutlinerPanel* outliner() const { return m_outliner; }
    PropertiesPanel* properties() const { return m_properties; }
    TransferFunctionPanel* transferFunctionPanel() const { return m_transferFunction; }
    RenderSettingsPanel* renderSettingsPanel() const { return m_renderSettings; }

    /// Opens a scene file; on failure shows the message and keeps the current scene.
    bool openScene(const QString& path);
    /// Loads a volume (a raw file or phantom:NAME[:N]) in the background with a progress
    /// dialog that can cancel; on success it becomes the scene's volume node, on failure a
    /// message says why and the scene stays as it was. askFirst: confirm replacing a volume.
    void openVolume(const QString& source, bool askFirst = false);
    /// The volume the application starts with: once loaded it is the document's unedited
    /// state (no undo step, nothing to save).
    void openStartupVolume(const QString& source);
    VolumeLoader* volumeLoader() const { return m_loader; }
    /// Writes a PNG of the whole window; false (with a message box) on failure.
    bool saveScreenshot(const QString& path);
    void setTool(Tool tool);
    /// One large view (the one with focus) or all four.
    void setSingleView(bool single);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildViewports();
    void buildDocks();
    void buildMenus();
    void addPrimitive(core::NodeKind kind);
    bool maybeSave();
    bool save();
    bool saveAs();
    void chooseAndOpen();
    void chooseVolume();
    void volumeLoaded(const LoadedVolume& loaded);
    void closeProgress();
    void chooseScreenshot();
    void frameSelection();
    /// Frames every view on the whole scene.
    void frameAll();
    void resetCameras();
    void lookFrom(float azimuth, float elevation);
    void rememberRecent(const QString& path);
    void rebuildRecentMenu();
    void updateTitle();
    std::vector<core::ViewCamera> cameras() const;
    ViewportWidget* activeViewport() const;

    SceneDocument* m_document;
    GpuShare m_gpuShare;
    VolumeLoader* m_loader;
    QProgressDialog* m_progress = nullptr;
    std::array<ViewportWidget*, 4> m_viewports{};
    OutlinerPanel* m_outliner = nullptr;
    PropertiesPanel* m_properties = nullptr;
    TransferFunctionPanel* m_transferFunction = nullptr;
    RenderSettingsPanel* m_renderSettings = nullptr;
    QActionGroup* m_tools = nullptr;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_frameTime = nullptr;
    QLabel* m_downsampled = nullptr;  // in the status bar while a downsampled copy shows
    bool m_singleView = false;
    bool m_startupLoad = false;
};

}  // namespace voxscope::ui
