#pragma once

#include <QMainWindow>
#include <array>
#include <optional>

#include "core/scene/scene.h"
#include "ui/document/scene_document.h"
#include "ui/shell/user_messages.h"
#include "ui/views/view_grid.h"
#include "ui/views/viewport_widget.h"

class QActionGroup;
class QDockWidget;
class QLabel;

namespace voxscope::ui {

class OutlinerPanel;
class PropertiesPanel;
class RenderSettingsPanel;
class TransferFunctionPanel;
class SceneDocument;
class LoadWorkflow;
class SceneFiles;
class VolumeLoader;

/// The modelling application's window: four viewports (perspective, top, front, side) or one
/// large one, the scene outliner and the properties docks, menus, a toolbar and a status bar.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// How the views draw: with OpenGL where a 3.3 context can be made, else on the CPU,
    /// saying why (OpenGl: --renderer gpu); on the CPU whatever OpenGL offers (Cpu: --renderer
    /// cpu); or (Automatic: --renderer auto, the application's default) as OpenGl, except on a
    /// driver that rasterises on the CPU (llvmpipe), where the fast CPU ray caster draws the
    /// same pictures in about half the time (`make bench-compare` measures both).
    enum class ViewDrawing { OpenGl, Cpu, Automatic };

    static constexpr int kViewCount = ViewGrid::kViewCount;  // perspective, top, front, side

    explicit MainWindow(ViewDrawing drawing = ViewDrawing::OpenGl);
    ~MainWindow() override;

    SceneDocument& document() { return *m_document; }
    ViewportWidget* viewport(int index) const;
    OutlinerPanel* outliner() const { return m_outliner; }
    PropertiesPanel* properties() const { return m_properties; }
    TransferFunctionPanel* transferFunctionPanel() const { return m_transferFunction; }
    RenderSettingsPanel* renderSettingsPanel() const { return m_renderSettings; }
    /// A visible view has a frame asked for and not yet shown (a CPU view's worker thread may
    /// still hold the document's volume).
    bool framesPending() const;
    /// Why the views draw on the CPU, or empty where they draw with OpenGL.
    QString cpuReason() const { return m_drawing.cpuReason; }

    /// Opens a scene file; on failure shows the message and keeps the current scene.
    bool openScene(const QString& path);
    /// Loads a volume (a raw file or phantom:NAME[:N]) in the background (LoadWorkflow).
    /// askFirst: confirm replacing a volume.
    void openVolume(const QString& source, bool askFirst = false);
    /// The volume the application starts with: once loaded it is the document's unedited
    /// state (no undo step, nothing to save).
    void openStartupVolume(const QString& source);
    /// Nobody is there to answer (voxscope --screenshot): a volume too large for the GPU is
    /// shown as a downsampled copy without asking, and warnings are one line each on stderr
    /// instead of message boxes that would wait forever.
    void setUnattended(bool unattended) { m_messages.setUnattended(unattended); }
    VolumeLoader* volumeLoader() const;
    /// Writes a PNG of the whole window, once views that draw on the CPU have their frames;
    /// false (with a message box) on failure.
    bool saveScreenshot(const QString& path);
    void setTool(Tool tool);
    /// One large view (the one with focus) or all four.
    void setSingleView(bool single);
    /// The first start's layout for a screen of this size: 1280 x 860 where that fits; on a
    /// smaller screen the window fills it and the docks share one column as tabs, so that the
    /// four views keep a usable size.
    void fitTo(QSize available);

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildStatusBar();
    void buildDocks();
    void addDock(const QString& title, const char* objectName, QWidget* panel,
                 Qt::DockWidgetArea area);
    void buildMenus();
    void addPrimitive(core::NodeKind kind);
    void chooseAndOpen();
    void chooseVolume();
    void chooseDicomFolder();
    void chooseScreenshot();
    void updateTitle();

    SceneDocument* m_document;
    UserMessages m_messages;
    struct DrawingChoice {
        QString cpuReason;   // why the views draw on the CPU, or empty
        QString glRenderer;  // the OpenGL driver's GL_RENDERER, where it was asked
    };
    static DrawingChoice chooseDrawing(ViewDrawing drawing);
    DrawingChoice m_drawing;
    ViewGrid* m_views;
    LoadWorkflow* m_load;
    SceneFiles* m_files;
    OutlinerPanel* m_outliner = nullptr;
    PropertiesPanel* m_properties = nullptr;
    TransferFunctionPanel* m_transferFunction = nullptr;
    RenderSettingsPanel* m_renderSettings = nullptr;
    std::vector<QDockWidget*> m_docks;  // in the View > Panels menu
    QActionGroup* m_tools = nullptr;
    QLabel* m_volumeInfo = nullptr;  // the volume's size, spacing and value range
    QLabel* m_frameTime = nullptr;
    QLabel* m_downsampled = nullptr;  // in the status bar while a downsampled copy shows
};

}  // namespace voxscope::ui
