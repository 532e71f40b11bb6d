#include "ui/shell/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QToolBar>

#include "core/base/input_error.h"
#include "core/scene/framing.h"
#include "core/volume/downsample.h"
#include "core/volume/volume.h"
#include "ui/document/scene_document.h"
#include "ui/document/scene_files.h"
#include "ui/loading/load_workflow.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/outliner_panel.h"
#include "ui/panels/properties_panel.h"
#include "ui/panels/render_settings_panel.h"
#include "ui/shell/help_menu.h"
#include "ui/shell/opengl_support.h"
#include "ui/transfer/transfer_function_panel.h"
#include "ui/views/interaction/look_from.h"
#include "ui/views/view_grid.h"
#include "ui/views/view_surface.h"

namespace voxscope::ui {

namespace {

struct PrimitiveEntry {
    core::NodeKind kind;
    const char* label;
};
constexpr PrimitiveEntry kPrimitives[] = {
    {core::NodeKind::Cube, QT_TRANSLATE_NOOP("MainWindow", "Cube")},
    {core::NodeKind::Sphere, QT_TRANSLATE_NOOP("MainWindow", "Sphere")},
    {core::NodeKind::Cylinder, QT_TRANSLATE_NOOP("MainWindow", "Cylinder")},
    {core::NodeKind::Cone, QT_TRANSLATE_NOOP("MainWindow", "Cone")},
    {core::NodeKind::Torus, QT_TRANSLATE_NOOP("MainWindow", "Torus")},
    {core::NodeKind::Plane, QT_TRANSLATE_NOOP("MainWindow", "Plane")},
};

// A dock's panel in a scroll area that asks for the panel's whole size (QScrollArea's own hint
// stops at 24 lines): where there is room nothing scrolls; a small screen, or a dock made
// narrow, scrolls instead of cutting the panel or pushing the window off the screen.
class DockScrollArea final : public QScrollArea {
public:
    QSize sizeHint() const override {
        const QSize panel = widget() ? widget()->sizeHint() : QSize();
        return panel + QSize(verticalScrollBar()->sizeHint().width(), 0);
    }
};

}  // namespace

MainWindow::MainWindow(ViewDrawing drawing)
    : m_document(new SceneDocument(this)),
      m_messages(this),
      m_drawing(chooseDrawing(drawing)),
      m_views(new ViewGrid(*m_document, m_drawing.cpuReason)),
      // What the GPU holds is asked before each load through the active view (the one place
      // that asks).
      m_load(new LoadWorkflow(
          *m_document, m_messages,
          [this] { return m_views->activeViewport()->surface()->gpuLimits(); }, this)),
      m_files(new SceneFiles(
          *m_document, m_messages, [this] { return m_views->cameras(); }, this)) {
    setAcceptDrops(true);
    setCentralWidget(m_views);
    connect(m_load, &LoadWorkflow::volumeShown, this, [this](bool fresh) {
        if (fresh) {
            m_views->frameSelection();  // the new volume, selected
            const QString source = m_document->loadedVolume().source;
            if (QFileInfo::exists(source)) {
                m_files->rememberRecent(source);  // volume files and DICOM folders too
            }
        }
    });
    connect(m_files, &SceneFiles::recentChosen, this, [this](const QString& path) {
        if (SceneFiles::isSceneFile(path)) {
            openScene(path);
        } else {
            openVolume(path, true);
        }
    });
    buildStatusBar();
    buildDocks();
    buildMenus();
    connect(&m_document->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(m_document, &SceneDocument::filePathChanged, this, &MainWindow::updateTitle);
    // The title and the status bar mark a downsampled volume while the scene shows it.
    connect(m_document, &SceneDocument::volumeChanged, this, &MainWindow::updateTitle);
    connect(m_document, &SceneDocument::sceneChanged, this, &MainWindow::updateTitle);
    updateTitle();
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    if (!settings.contains("window/geometry")) {
        fitTo(screen()->availableGeometry().size());
    }
}

MainWindow::~MainWindow() = default;

MainWindow::DrawingChoice MainWindow::chooseDrawing(ViewDrawing drawing) {
    if (drawing == ViewDrawing::Cpu) {
        return {tr("chosen with --renderer cpu"), {}};
    }
    const OpenGlSupport gl = probeOpenGl();
    if (!gl.usable) {
        return {gl.reason, gl.renderer};
    }
    if (drawing == ViewDrawing::Automatic && gl.software) {
        // Short: the status bar holds it beside the volume's facts and the frame time.
        return {tr("faster than %1, software OpenGL").arg(shortRendererName(gl.renderer)),
                gl.renderer};
    }
    return {{}, gl.renderer};
}

ViewportWidget* MainWindow::viewport(int index) const { return m_views->viewport(index); }

void MainWindow::buildDocks() {
    m_outliner = new OutlinerPanel(*m_document);
    addDock(tr("Scene"), "sceneDock", m_outliner, Qt::LeftDockWidgetArea);
    m_properties = new PropertiesPanel(*m_document);
    addDock(tr("Properties"), "propertiesDock", m_properties, Qt::RightDockWidgetArea);
    m_transferFunction = new TransferFunctionPanel(*m_document);
    addDock(tr("Transfer function"), "transferFunctionDock", m_transferFunction,
            Qt::RightDockWidgetArea);
    connect(m_views, &ViewGrid::peakRequested, m_transferFunction,
            &TransferFunctionPanel::addTransferPeakAt);
    m_renderSettings = new RenderSettingsPanel(*m_document);
    addDock(tr("Render settings"), "renderSettingsDock", m_renderSettings, Qt::LeftDockWidgetArea);
}

void MainWindow::addDock(const QString& title, const char* objectName, QWidget* panel,
                         Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);  // the key restoreState keeps its place under
    // A panel larger than its share of a small screen (1024 x 700) scrolls, rather than
    // pushing the status bar over its last rows or squeezing the views.
    auto* scroll = new DockScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    m_docks.push_back(dock);
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, [this] {
        if (m_files->maybeSave()) {
            m_document->clear();
            m_views->resetCameras();
        }
    });
    file->addAction(tr("&Open scene..."), QKeySequence::Open, this, &MainWindow::chooseAndOpen);
    QAction* openVolumeAction =
        file->addAction(tr("Open &volume..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this,
                        &MainWindow::chooseVolume);
    file->addAction(tr("Open &DICOM folder..."), this, &MainWindow::chooseDicomFolder);
    m_files->setRecentMenu(file->addMenu(tr("Open &recent")));
    file->addAction(tr("&Save"), QKeySequence::Save, m_files, &SceneFiles::save);
    file->addAction(tr("Save &as..."), QKeySequence::SaveAs, m_files, &SceneFiles::saveAs);
    file->addAction(tr("Save scree&nshot..."), QKeySequence(Qt::Key_F12), this,
                    &MainWindow::chooseScreenshot);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack().createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setProperty("helpName", tr("Undo"));  // its text names the step it undoes
    QAction* redo = m_document->undoStack().createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redo->setProperty("helpName", tr("Redo"));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Duplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), this,
                    [this] { m_document->duplicateNode(m_document->selected()); });
    edit->addAction(tr("De&lete"), QKeySequence::Delete, this,
                    [this] { m_document->removeNode(m_document->selected()); });

    QToolBar* toolbar = addToolBar(tr("Tools"));
    toolbar->setObjectName("toolsToolbar");
    QMenu* add = menuBar()->addMenu(tr("&Add"));
    add->addAction(openVolumeAction);  // the same action as File > Open volume...
    add->addSeparator();
    for (const PrimitiveEntry& entry : kPrimitives) {
        QAction* action = add->addAction(tr(entry.label), this,
                                         [this, kind = entry.kind] { addPrimitive(kind); });
        action->setToolTip(tr("Add a %1 beside the scene").arg(tr(entry.label).toLower()));
        toolbar->addAction(action);
    }
    toolbar->addSeparator();

    m_tools = new QActionGroup(this);
    const std::pair<Tool, QString> tools[] = {{Tool::Select, tr("Select (Q)")},
                                              {Tool::Translate, tr("Move (W)")},
                                              {Tool::Rotate, tr("Turn (E)")},
                                              {Tool::Crop, tr("Crop (C)")}};
    const Qt::Key keys[] = {Qt::Key_Q, Qt::Key_W, Qt::Key_E, Qt::Key_C};
    const QString tips[] = {
        tr("A left click selects what the picture shows there"),
        tr("A left drag on a node moves it in the plane facing you"),
        tr("A left drag on a node turns it about its origin"),
        tr("Handles on the crop box's faces and on the clip plane: drag them to cut")};
    for (int i = 0; i < 4; ++i) {
        QAction* action = toolbar->addAction(tools[i].second);
        action->setToolTip(tips[i]);
        action->setCheckable(true);
        action->setShortcut(keys[i]);
        action->setData(int(tools[i].first));
        m_tools->addAction(action);
        connect(action, &QAction::triggered, this,
                [this, tool = tools[i].first] { setTool(tool); });
    }
    m_tools->actions().front()->setChecked(true);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* single = view->addAction(tr("&One large view"));
    single->setCheckable(true);
    single->setShortcut(Qt::Key_F4);
    connect(single, &QAction::toggled, this, &MainWindow::setSingleView);
    QAction* legend = view->addAction(tr("Colour &legend"));
    legend->setCheckable(true);
    legend->setToolTip(tr("The transfer function's colours and opacity by value, in the 3D view"));
    connect(legend, &QAction::toggled, m_views, &ViewGrid::setLegendVisible);
    view->addAction(tr("&Reset cameras"), QKeySequence(Qt::Key_Home), m_views, &ViewGrid::home);
    view->addAction(tr("&Frame selection"), QKeySequence(Qt::Key_F), m_views,
                    &ViewGrid::frameSelection);
    view->addSeparator();
    // The six standard views of a scan by the patient direction's letter; the digits are the
    // perspective view's under the cursor (look_from.h).
    QMenu* lookFrom = view->addMenu(tr("Look &from"));
    for (const LookFrom& standard : kLookFrom) {
        QAction* action = lookFrom->addAction(tr(standard.text), this, [this, standard] {
            m_views->lookFrom(standard.azimuthDeg, standard.elevationDeg);
        });
        action->setShortcut(standard.letter);
    }
    // A closed panel comes back from here (as from the toolbar's context menu).
    view->addSeparator();
    QMenu* panels = view->addMenu(tr("&Panels"));
    for (QDockWidget* dock : m_docks) {
        panels->addAction(dock->toggleViewAction());
    }
    addHelpMenu(*this, m_drawing.cpuReason.isEmpty() ? m_drawing.glRenderer : QString());
}

void MainWindow::setTool(Tool tool) {
    m_views->setTool(tool);
    for (QAction* action : m_tools->actions()) {
        action->setChecked(action->data().toInt() == int(tool));
    }
}

void MainWindow::setSingleView(bool single) { m_views->setSingleView(single); }

void MainWindow::addPrimitive(core::NodeKind kind) {
    for (const PrimitiveEntry& entry : kPrimitives) {
        if (entry.kind == kind) {
            // Numbered names ("Cube 2") so that the outliner tells nodes apart.
            int count = 1;
            for (const core::NodeId id : m_document->scene().depthFirst()) {
                count += m_document->scene().node(id).kind == kind;
            }
            const core::NodeId id =
                m_document->addNode(kind, QString("%1 %2").arg(tr(entry.label)).arg(count),
                                    core::placeNewPrimitive(m_document->scene()));
            m_views->frameAllWhereOutOfView(id);  // placed beside the scene: maybe out of view
        }
    }
}

bool MainWindow::openScene(const QString& path) {
    std::vector<core::ViewCamera> views;
    std::optional<core::VolumeState> volume;
    try {
        m_document->load(path, &views, &volume);
    } catch (const core::InputError& e) {
        m_messages.warn(tr("Cannot open scene"), QString::fromStdString(e.what()));
        return false;
    }
    if (!m_views->setCameras(views)) {
        m_views->frameAll();  // a scene written by hand, or by another tool: show all of it
    }
    // The document has let go of the previous volume: until this one loads, the volume node
    // shows nothing rather than another scene's data.
    if (volume) {
        m_load->openSceneVolume(QString::fromStdString(volume->source), path,
                                QString::fromStdString(volume->series));
    }
    m_files->rememberRecent(path);
    return true;
}

void MainWindow::chooseAndOpen() {
    if (!m_files->maybeSave()) {
        return;
    }
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open scene"), {}, tr(SceneFiles::kFilter));
    if (!path.isEmpty()) {
        openScene(path);
    }
}

void MainWindow::chooseVolume() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open volume"), {},
        tr("Volumes (*.raw *.dat *.nrrd *.nhdr *.mha *.mhd *.nii *.nii.gz *.dcm);;"
           "Raw volumes (*.raw *.dat);;NRRD (*.nrrd *.nhdr);;MetaImage (*.mha *.mhd);;"
           "NIfTI (*.nii *.nii.gz);;DICOM (*.dcm);;All files (*)"));
    if (!path.isEmpty()) {
        openVolume(path, true);
    }
}

// A DICOM series is a folder of files: the folder is what a user picks (core::openVolume reads
// the series with the most images in it).
void MainWindow::chooseDicomFolder() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open DICOM folder"));
    if (!folder.isEmpty()) {
        openVolume(folder, true);
    }
}

void MainWindow::openVolume(const QString& source, bool askFirst) {
    m_load->openVolume(source, askFirst);
}

void MainWindow::openStartupVolume(const QString& source) { m_load->openStartupVolume(source); }

VolumeLoader* MainWindow::volumeLoader() const { return m_load->loader(); }

bool MainWindow::framesPending() const { return m_views->framesPending(); }

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) {
        return;
    }
    const QString path = urls.front().toLocalFile();
    if (path.endsWith(".json", Qt::CaseInsensitive)) {
        if (m_files->maybeSave()) {
            openScene(path);
        }
    } else {
        openVolume(path, true);
    }
    event->acceptProposedAction();
}

bool MainWindow::saveScreenshot(const QString& path) {
    // Views drawn on the CPU draw on worker threads: the picture waits for their frames.
    m_views->waitForFrames();
    if (!grab().save(path)) {
        m_messages.warn(tr("Cannot save screenshot"),
                        tr("%1: expected a writable PNG file, found an error").arg(path));
        return false;
    }
    return true;
}

void MainWindow::chooseScreenshot() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "voxscope.png",
                                                      tr("PNG images (*.png)"));
    if (!path.isEmpty()) {
        saveScreenshot(path);
    }
}

// The window's shortcuts (Q/W/E, F, F4, ...) work wherever the keyboard is in it, but only while
// it has the keyboard: without a window manager (a bare X server, some remote desktops) nobody
// gives it to a window that opens, and the keys did nothing until a view was clicked. So the
// window asks for it itself. (A dialog that closes gives it back to its parent: QDialog does.)
void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    activateWindow();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!m_files->maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
}

}  // namespace voxscope::ui
