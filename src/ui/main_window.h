#pragma once

#include <QMainWindow>
#include <array>
#include <optional>

#include "core/scene/scene.h"
#include "render/gpu_limits.h"
#include "ui/cpu_share.h"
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
    /// How the views draw: with OpenGL where a 3.3 context can be made (else on the CPU,
    /// saying why), or on the CPU whatever OpenGL offers (--renderer cpu).
    enum class ViewDrawing { Automatic, Cpu };

    static constexpr int kViewCount = 4;  // perspective, top, front and side

    explicit MainWindow(ViewDrawing drawing = ViewDrawing::Automatic);
    ~MainWindow() override;

    SceneDocument& document() { return *m_document; }
    ViewportWidget* viewport(int index) const { return m_viewports[index]; }
    OutlinerPanel* outliner() const { return m_outliner; }
    PropertiesPanel* properties() const { return m_properties; }
    TransferFunctionPanel* transferFunctionPanel() const { return m_transferFunction; }
    RenderSettingsPanel* renderSettingsPanel() const { return m_renderSettings; }
    /// A visible view drawing on the CPU has a frame asked for and not yet shown; its worker
    /// thread may still hold the document's volume.
    bool cpuFramesPending() const;

    /// Opens a scene file; on failure shows the message and keeps the current scene.
    bool openScene(const QString& path);
    /// Loads a volume (a raw file or phantom:NAME[:N]) in the background with a progress
    /// dialog that can cancel; on success it becomes the scene's volume node, on failure a
    /// message says why and the scene stays as it was. askFirst: confirm replacing a volume.
    void openVolume(const QString& source, bool askFirst = false);
    /// The volume the application starts with: once loaded it is the document's unedited
    /// state (no undo step, nothing to save).
    void openStartupVolume(const QString& source);
    /// Nobody is there to answer (voxscope --screenshot): a volume too large for the GPU is
    /// shown as a downsampled copy without asking, and warnings are one line each on stderr
    /// instead of message boxes that would wait forever.
    void setUnattended(bool unattended) { m_unattended = unattended; }
    VolumeLoader* volumeLoader() const { return m_loader; }
    /// Writes a PNG of the whole window, once views that draw on the CPU have their frames;
    /// false (with a message box) on failure.
    bool saveScreenshot(const QString& path);
    void setTool(Tool tool);
    /// One large view (the one with focus) or all four.
    void setSingleView(bool single);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildViewports(ViewDrawing drawing);
    void buildDocks();
    void buildMenus();
    void addPrimitive(core::NodeKind kind);
    bool maybeSave();
    bool save();
    bool saveAs();
    void chooseAndOpen();
    void chooseVolume();
    /// scene: the scene file whose volume this is, named if it fails; empty for a volume alone.
    void startLoad(const QString& source, const QString& scene);
    /// What the GPU can hold, asked before each load (the one place that asks); nullopt where
    /// the views draw on the CPU or no GL context can be made: a volume is then taken as it is.
    std::optional<render::GpuLimits> gpuLimits() const;
    void volumeTooLarge(const LoadedVolume& volume, glm::ivec3 factors);
    bool takeDownsampledCopy(const LoadedVolume& volume, glm::ivec3 factors);
    void volumeLoaded(const LoadedVolume& loaded);
    void volumeFailed(const QString& message);
    /// A message box, or when unattended a line on stderr.
    void warn(const QString& title, const QString& message);
    void showProgress(const QString& label);
    void closeProgress();
    void chooseScreenshot();
    void waitForCpuFrames();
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
    CpuShare m_cpuShare;
    VolumeLoader* m_loader;
    QProgressDialog* m_progress = nullptr;
    std::array<ViewportWidget*, kViewCount> m_viewports{};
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
    bool m_unattended = false;
    // Of the load running: the limits its budget came from (the question about a volume too
    // large quotes them), and the scene it is for (empty for a volume opened alone).
    std::optional<render::GpuLimits> m_loadLimits;
    QString m_loadScene;
};

}  // namespace voxscope::ui
