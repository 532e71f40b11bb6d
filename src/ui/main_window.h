#pragma once

#include <QMainWindow>
#include <array>

#include "core/scene.h"
#include "ui/viewport_widget.h"

class QActionGroup;
class QLabel;
class QMenu;

namespace voxscope::ui {

class OutlinerPanel;
class PropertiesPanel;
class SceneDocument;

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

    /// Opens a scene file; on failure shows the message and keeps the current scene.
    bool openScene(const QString& path);
    /// Writes a PNG of the whole window; false (with a message box) on failure.
    bool saveScreenshot(const QString& path);
    void setTool(Tool tool);
    /// One large view (the one with focus) or all four.
    void setSingleView(bool single);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildViewports();
    void buildDocks();
    void buildMenus();
    void addPrimitive(core::NodeKind kind);
    bool maybeSave();
    bool save();
    bool saveAs();
    void chooseAndOpen();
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
    std::array<ViewportWidget*, 4> m_viewports{};
    OutlinerPanel* m_outliner = nullptr;
    PropertiesPanel* m_properties = nullptr;
    QActionGroup* m_tools = nullptr;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_frameTime = nullptr;
    bool m_singleView = false;
};

}  // namespace voxscope::ui
