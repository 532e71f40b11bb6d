#include "ui/shell/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "core/base/input_error.h"
#include "core/scene/framing.h"
#include "core/volume/downsample.h"
#include "core/volume/volume.h"
#include "ui/document/scene_document.h"
#include "ui/document/scene_files.h"
#include "ui/document/volume_facts.h"
#include "ui/loading/load_workflow.h"
#include "ui/loading/volume_fit.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/outliner_panel.h"
#include "ui/panels/properties_panel.h"
#include "ui/panels/render_settings_panel.h"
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

const QString kMouseHint = QObject::tr(
    "Left: select, drag to move or turn (W / E) | Right: orbit (pan in 2D views) | "
    "Middle or Shift+Right: pan | Wheel: zoom | F: frame selection");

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
        resize(1280, 860);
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

void MainWindow::buildStatusBar() {
    m_frameTime = new QLabel;
    m_frameTime->setMinimumWidth(m_frameTime->fontMetrics().horizontalAdvance("frame 0000.0 ms") +
                                 8);
    connect(m_views, &ViewGrid::frameTimed, this,
            [this](double ms) { m_frameTime->setText(tr("frame %1 ms").arg(ms, 0, 'f', 1)); });
    // Which renderer draws the views, always: a user comparing timings needs to know.
    if (!m_drawing.cpuReason.isEmpty()) {
        auto* note = new QLabel(tr("Views drawn on the CPU (%1)").arg(m_drawing.cpuReason));
        note->setObjectName("cpuViewsLabel");
        note->setStyleSheet("color: #b35c00;");
        statusBar()->addPermanentWidget(note);
    } else {
        // The driver's name without its details: the whole string is in the tooltip.
        const QString& renderer = m_drawing.glRenderer;
        const QString name = shortRendererName(renderer);
        auto* note = new QLabel(isSoftwareRenderer(renderer) ? tr("OpenGL: %1 (software)").arg(name)
                                                             : tr("OpenGL: %1").arg(name));
        note->setToolTip(renderer);
        note->setObjectName("openGlLabel");
        statusBar()->addPermanentWidget(note);
    }
    m_volumeInfo = new QLabel;
    m_volumeInfo->setObjectName("volumeInfoLabel");
    statusBar()->addPermanentWidget(m_volumeInfo);
    statusBar()->addPermanentWidget(m_frameTime);
    // Says, for as long as it shows, that the volume is a downsampled copy (volume_fit.h).
    m_downsampled = new QLabel;
    m_downsampled->setObjectName("downsampledLabel");
    m_downsampled->setStyleSheet("color: #b35c00; font-weight: bold;");
    m_downsampled->hide();
    statusBar()->addPermanentWidget(m_downsampled);
    statusBar()->showMessage(kMouseHint);
    // Under the cursor in a slice view: the voxel's value, index and position.
    for (int i = 0; i < ViewGrid::kViewCount; ++i) {
        connect(m_views->viewport(i), &ViewportWidget::sliceProbed, this,
                [this](const QString& text) {
                    statusBar()->showMessage(text.isEmpty() ? kMouseHint : text);
                });
    }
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
    dock->setWidget(panel);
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
    QAction* redo = m_document->undoStack().createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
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
        toolbar->addAction(action);
    }
    toolbar->addSeparator();

    m_tools = new QActionGroup(this);
    const std::pair<Tool, QString> tools[] = {{Tool::Select, tr("Select (Q)")},
                                              {Tool::Translate, tr("Move (W)")},
                                              {Tool::Rotate, tr("Turn (E)")},
                                              {Tool::Crop, tr("Crop (C)")}};
    const Qt::Key keys[] = {Qt::Key_Q, Qt::Key_W, Qt::Key_E, Qt::Key_C};
    for (int i = 0; i < 4; ++i) {
        QAction* action = toolbar->addAction(tools[i].second);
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
            m_document->addNode(kind, QString("%1 %2").arg(tr(entry.label)).arg(count),
                                core::placeNewPrimitive(m_document->scene()));
            m_views->frameAll();  // beside the scene, so every view takes it in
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

void MainWindow::updateTitle() {
    const QString name = m_document->filePath().isEmpty()
                             ? tr("untitled")
                             : QFileInfo(m_document->filePath()).fileName();
    const QString note = m_document->volumeNode() != core::kNoNode
                             ? downsampleNote(m_document->loadedVolume())
                             : QString();
    setWindowTitle(note.isEmpty() ? QString("%1[*] - Voxscope").arg(name)
                                  : QString("%1 (%2)[*] - Voxscope").arg(name, note));
    setWindowModified(m_document->isModified());
    const std::shared_ptr<const core::Volume>& volume = m_document->loadedVolume().volume;
    m_volumeInfo->setText(
        volume && m_document->volumeNode() != core::kNoNode ? volumeSummary(*volume) : QString());
    m_downsampled->setText(note.isEmpty() ? QString() : tr("Volume %1").arg(note));
    m_downsampled->setVisible(!note.isEmpty());
}

}  // namespace voxscope::ui
