#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>
#include <limits>

#include "core/base/input_error.h"
#include "ui/opengl_support.h"
#include "ui/outliner_panel.h"
#include "ui/properties_panel.h"
#include "ui/render_settings_panel.h"
#include "ui/scene_document.h"
#include "ui/transfer_function_panel.h"
#include "ui/volume_fit.h"
#include "ui/volume_loader.h"

namespace voxscope::ui {

namespace {

constexpr int kMaxRecentFiles = 8;
constexpr const char* kSceneFilter = "Voxscope scenes (*.json);;All files (*)";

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
    : m_document(new SceneDocument(this)), m_loader(new VolumeLoader(this)) {
    setAcceptDrops(true);
    connect(m_loader, &VolumeLoader::tooLarge, this, &MainWindow::volumeTooLarge);
    connect(m_loader, &VolumeLoader::loaded, this, &MainWindow::volumeLoaded);
    connect(m_loader, &VolumeLoader::failed, this, &MainWindow::volumeFailed);
    connect(m_loader, &VolumeLoader::finished, this, [this] {
        m_startupLoad = false;
        m_loadScene.clear();
        closeProgress();
    });
    buildViewports(drawing);
    buildDocks();
    buildMenus();
    m_frameTime = new QLabel;
    m_frameTime->setMinimumWidth(m_frameTime->fontMetrics().horizontalAdvance("frame 0000.0 ms") +
                                 8);
    statusBar()->addPermanentWidget(m_frameTime);
    // Says, for as long as it shows, that the volume is a downsampled copy (volume_fit.h).
    m_downsampled = new QLabel;
    m_downsampled->setObjectName("downsampledLabel");
    m_downsampled->setStyleSheet("color: #b35c00; font-weight: bold;");
    m_downsampled->hide();
    statusBar()->addPermanentWidget(m_downsampled);
    statusBar()->showMessage(kMouseHint);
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
    rebuildRecentMenu();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildViewports(ViewDrawing drawing) {
    // Why the views draw on the CPU, or empty when they draw with OpenGL.
    const QString cpuReason =
        drawing == ViewDrawing::Cpu ? tr("chosen with --renderer cpu") : probeOpenGl().reason;
    auto* grid = new QWidget;
    auto* layout = new QGridLayout(grid);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    const core::ViewKind kinds[] = {core::ViewKind::Perspective, core::ViewKind::Top,
                                    core::ViewKind::Front, core::ViewKind::Side};
    for (int i = 0; i < kViewCount; ++i) {
        m_viewports[i] =
            new ViewportWidget(*m_document, m_gpuShare, m_cpuShare, kinds[i], cpuReason);
        layout->addWidget(m_viewports[i], i / 2, i % 2);
        connect(m_viewports[i], &ViewportWidget::frameTimed, this,
                [this](double ms) { m_frameTime->setText(tr("frame %1 ms").arg(ms, 0, 'f', 1)); });
    }
    m_viewports[0]->setFocus();
    setCentralWidget(grid);
    if (!cpuReason.isEmpty()) {
        auto* note = new QLabel(tr("Views drawn on the CPU (%1)").arg(cpuReason));
        note->setObjectName("cpuViewsLabel");
        note->setStyleSheet("color: #b35c00;");
        statusBar()->addPermanentWidget(note);
    }
}

void MainWindow::buildDocks() {
    m_outliner = new OutlinerPanel(*m_document);
    auto* outlinerDock = new QDockWidget(tr("Scene"), this);
    outlinerDock->setObjectName("sceneDock");
    outlinerDock->setWidget(m_outliner);
    addDockWidget(Qt::LeftDockWidgetArea, outlinerDock);

    m_properties = new PropertiesPanel(*m_document);
    auto* propertiesDock = new QDockWidget(tr("Properties"), this);
    propertiesDock->setObjectName("propertiesDock");
    propertiesDock->setWidget(m_properties);
    addDockWidget(Qt::RightDockWidgetArea, propertiesDock);

    m_transferFunction = new TransferFunctionPanel(*m_document);
    auto* transferDock = new QDockWidget(tr("Transfer function"), this);
    transferDock->setObjectName("transferFunctionDock");
    transferDock->setWidget(m_transferFunction);
    addDockWidget(Qt::RightDockWidgetArea, transferDock);

    m_renderSettings = new RenderSettingsPanel(*m_document);
    auto* settingsDock = new QDockWidget(tr("Render settings"), this);
    settingsDock->setObjectName("renderSettingsDock");
    settingsDock->setWidget(m_renderSettings);
    addDockWidget(Qt::LeftDockWidgetArea, settingsDock);
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, [this] {
        if (maybeSave()) {
            m_document->clear();
            resetCameras();
        }
    });
    file->addAction(tr("&Open scene..."), QKeySequence::Open, this, &MainWindow::chooseAndOpen);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &as..."), QKeySequence::SaveAs, this, &MainWindow::saveAs);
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
    add->addAction(tr("&Volume..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this,
                   &MainWindow::chooseVolume);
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
                                              {Tool::Rotate, tr("Turn (E)")}};
    const Qt::Key keys[] = {Qt::Key_Q, Qt::Key_W, Qt::Key_E};
    for (int i = 0; i < 3; ++i) {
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
    view->addAction(tr("&Reset cameras"), QKeySequence(Qt::Key_Home), this,
                    &MainWindow::resetCameras);
    view->addAction(tr("&Frame selection"), QKeySequence(Qt::Key_F), this,
                    &MainWindow::frameSelection);
    view->addSeparator();
    view->addAction(tr("Look from the fr&ont"), QKeySequence(Qt::Key_1), this,
                    [this] { lookFrom(0, 0); });
    view->addAction(tr("Look from the &side"), QKeySequence(Qt::Key_3), this,
                    [this] { lookFrom(90, 0); });
    view->addAction(tr("Look from the &top"), QKeySequence(Qt::Key_7), this,
                    [this] { lookFrom(0, 89); });
}

void MainWindow::setTool(Tool tool) {
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setTool(tool);
    }
    for (QAction* action : m_tools->actions()) {
        action->setChecked(action->data().toInt() == int(tool));
    }
}

void MainWindow::setSingleView(bool single) {
    m_singleView = single;
    ViewportWidget* active = activeViewport();
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setVisible(!single || viewport == active);
    }
}

ViewportWidget* MainWindow::activeViewport() const {
    for (ViewportWidget* viewport : m_viewports) {
        if (viewport->hasFocus()) {
            return viewport;
        }
    }
    return m_viewports[0];
}

void MainWindow::addPrimitive(core::NodeKind kind) {
    for (const PrimitiveEntry& entry : kPrimitives) {
        if (entry.kind == kind) {
            // Numbered names ("Cube 2") so that the outliner tells nodes apart.
            int count = 1;
            for (const core::NodeId id : m_document->scene().depthFirst()) {
                count += m_document->scene().node(id).kind == kind;
            }
            m_document->addNode(kind, QString("%1 %2").arg(tr(entry.label)).arg(count));
        }
    }
}

namespace {

// A sphere around a node's shape: the unit shapes fit in radius sqrt(3) / 2, scaled by the
// longest axis of the node's world transform.
std::pair<glm::vec3, float> boundingSphere(const core::Scene& scene, core::NodeId id) {
    const glm::mat4 world = scene.worldMatrix(id);
    const float longestAxis =
        std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])),
                  glm::length(glm::vec3(world[2]))});
    return {glm::vec3(world * glm::vec4(0, 0, 0, 1)), 0.87f * longestAxis};
}

}  // namespace

void MainWindow::frameSelection() {
    const core::NodeId id = m_document->selected();
    if (id == core::kNoNode) {
        frameAll();
        return;
    }
    const auto [centre, radius] = boundingSphere(m_document->scene(), id);
    for (ViewportWidget* viewport : m_viewports) {
        viewport->camera().frame(centre, radius);
        viewport->redraw();
    }
}

void MainWindow::frameAll() {
    const core::Scene& scene = m_document->scene();
    if (scene.empty()) {
        resetCameras();
        return;
    }
    // Centre on the mean of the nodes' centres; the radius reaches the farthest sphere's edge.
    glm::vec3 centre(0.0f);
    for (const core::NodeId id : scene.depthFirst()) {
        centre += boundingSphere(scene, id).first / float(scene.size());
    }
    float radius = 0.0f;
    for (const core::NodeId id : scene.depthFirst()) {
        const auto [nodeCentre, nodeRadius] = boundingSphere(scene, id);
        radius = std::max(radius, glm::length(nodeCentre - centre) + nodeRadius);
    }
    for (ViewportWidget* viewport : m_viewports) {
        viewport->camera().frame(centre, radius);
        viewport->redraw();
    }
}

void MainWindow::resetCameras() {
    for (ViewportWidget* viewport : m_viewports) {
        viewport->setCamera(core::ViewCamera::standard(viewport->camera().kind));
    }
}

void MainWindow::lookFrom(float azimuth, float elevation) {
    core::ViewCamera camera = m_viewports[0]->camera();
    camera.orbit.azimuthDeg = azimuth;
    camera.orbit.elevationDeg = elevation;
    m_viewports[0]->setCamera(camera);
}

std::vector<core::ViewCamera> MainWindow::cameras() const {
    std::vector<core::ViewCamera> views;
    for (const ViewportWidget* viewport : m_viewports) {
        views.push_back(viewport->camera());
    }
    return views;
}

bool MainWindow::openScene(const QString& path) {
    std::vector<core::ViewCamera> views;
    std::optional<core::VolumeState> volume;
    try {
        m_document->load(path, &views, &volume);
    } catch (const core::InputError& e) {
        warn(tr("Cannot open scene"), QString::fromStdString(e.what()));
        return false;
    }
    if (views.size() == m_viewports.size()) {
        for (std::size_t i = 0; i < views.size(); ++i) {
            m_viewports[i]->setCamera(views[i]);
        }
    } else {
        frameAll();  // a scene written by hand, or by another tool: show all of it
    }
    // The document has let go of the previous volume: until this one loads, the volume node
    // shows nothing rather than another scene's data.
    if (volume && !m_loader->isRunning()) {
        m_startupLoad = m_startupLoad || !m_document->isModified();
        startLoad(QString::fromStdString(volume->source), path);
    }
    rememberRecent(path);
    return true;
}

void MainWindow::chooseAndOpen() {
    if (!maybeSave()) {
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scene"), {}, tr(kSceneFilter));
    if (!path.isEmpty()) {
        openScene(path);
    }
}

void MainWindow::chooseVolume() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open volume"), {}, tr("Raw volumes (*.raw *.dat);;All files (*)"));
    if (!path.isEmpty()) {
        openVolume(path, true);
    }
}

void MainWindow::openVolume(const QString& source, bool askFirst) {
    if (m_loader->isRunning()) {
        return;
    }
    if (askFirst && m_document->volumeNode() != core::kNoNode) {
        const auto answer = QMessageBox::question(
            this, tr("Replace the volume?"),
            tr("The scene holds a volume already, and it shows one at a time. Replace it with %1?")
                .arg(QFileInfo(source).fileName()));
        if (answer != QMessageBox::Yes) {
            return;
        }
    }
    startLoad(source, QString());
}

void MainWindow::startLoad(const QString& source, const QString& scene) {
    m_loadScene = scene;
    // Asked before the load, so that the loader's thread knows at once whether the volume
    // fits: one that does not gets no histogram or gradients of its own (a copy replaces it).
    m_loadLimits = gpuLimits();
    showProgress(tr("Loading %1...").arg(QFileInfo(source).fileName()));
    m_loader->start(source,
                    m_loadLimits ? std::optional(m_loadLimits->volumeBudget()) : std::nullopt);
}

std::optional<render::GpuLimits> MainWindow::gpuLimits() const {
    // Views that draw on the CPU have no texture limits.
    const ViewportWidget* view = activeViewport();
    return view->drawsOnCpu() ? std::nullopt : queryGpuLimits(view->openGlCanvas());
}

void MainWindow::showProgress(const QString& label) {
    m_progress = new QProgressDialog(label, tr("Cancel"), 0, 1000, this);
    m_progress->setWindowModality(Qt::WindowModal);
    m_progress->setMinimumDuration(400);  // small files load before it would show
    connect(m_progress, &QProgressDialog::canceled, m_loader, &VolumeLoader::cancel);
    auto* poll = new QTimer(m_progress);
    connect(poll, &QTimer::timeout, this, [this] {
        if (m_progress) {
            m_progress->setValue(int(1000 * m_loader->progress()));
        }
    });
    poll->start(50);
}

void MainWindow::openStartupVolume(const QString& source) {
    m_startupLoad = true;
    openVolume(source);
}

void MainWindow::closeProgress() {
    if (m_progress) {
        // Hidden now: the deletion waits for this event loop, and a question may come first.
        // reset() also stops the dialog's own timer, which setValue(0) starts and which would
        // show it again after 400 ms, window-modal over that question.
        m_progress->reset();
        m_progress->hide();
        m_progress->deleteLater();
        m_progress = nullptr;
    }
}

// A volume the GPU cannot hold is never cut silently: the user is told and offered a
// downsampled copy, which the loader makes on its thread, or keeps the current volume.
void MainWindow::volumeTooLarge(const LoadedVolume& volume, glm::ivec3 factors) {
    closeProgress();  // the read is over: it must not pop up over the question
    if (!takeDownsampledCopy(volume, factors)) {
        m_loader->decline();
        return;
    }
    showProgress(tr("Downsampling %1...").arg(QFileInfo(volume.source).fileName()));
    m_loader->downsample();
}

bool MainWindow::takeDownsampledCopy(const LoadedVolume& volume, glm::ivec3 factors) {
    const render::GpuLimits& limits = *m_loadLimits;  // a load without limits has no budget
    if (!copyFitsGpu(volume, limits, factors)) {
        warn(tr("Volume too large"), noCopyFitsMessage(volume, limits));
        return false;
    }
    if (m_unattended) {
        warn(tr("Volume too large for the GPU"),
             downsampledWithoutAskingNote(volume, limits, factors));
        return true;
    }
    return askToLoadDownsampled(this, volume, limits, factors);
}

void MainWindow::volumeFailed(const QString& message) {
    if (m_loadScene.isEmpty()) {
        warn(m_loader->isDownsampling() ? tr("Cannot downsample") : tr("Cannot open volume"),
             message);
        return;
    }
    // One arg() call: a scene name holding "%2" must not be replaced by the message.
    warn(tr("Cannot open the scene's volume"),
         tr("%1: its volume did not load, so its volume node shows nothing (saving the scene "
            "keeps the volume's path). %2")
             .arg(QFileInfo(m_loadScene).fileName(), message));
}

void MainWindow::warn(const QString& title, const QString& message) {
    if (m_unattended) {
        // One line, as the command line reports (contracts section 4).
        std::fprintf(stderr, "voxscope: %s\n", qPrintable(message.simplified()));
        return;
    }
    QMessageBox::warning(this, title, message);
}

void MainWindow::volumeLoaded(const LoadedVolume& loaded) {
    const bool firstNode = m_document->scene().empty();
    m_document->setVolume(loaded);
    if (firstNode) {
        frameAll();
    }
    if (m_startupLoad) {
        m_startupLoad = false;
        m_document->undoStack().clear();
    }
}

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
        if (maybeSave()) {
            openScene(path);
        }
    } else {
        openVolume(path, true);
    }
    event->acceptProposedAction();
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty()) {
        return saveAs();
    }
    try {
        m_document->save(m_document->filePath(), cameras());
    } catch (const core::InputError& e) {
        QMessageBox::warning(this, tr("Cannot save scene"), QString::fromStdString(e.what()));
        return false;
    }
    rememberRecent(m_document->filePath());
    return true;
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save scene"), m_document->filePath(),
                                                tr(kSceneFilter));
    if (path.isEmpty()) {
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += ".json";
    }
    try {
        m_document->save(path, cameras());
    } catch (const core::InputError& e) {
        QMessageBox::warning(this, tr("Cannot save scene"), QString::fromStdString(e.what()));
        return false;
    }
    rememberRecent(path);
    return true;
}

bool MainWindow::cpuFramesPending() const {
    return std::any_of(m_viewports.begin(), m_viewports.end(), [](const ViewportWidget* view) {
        return view->isVisible() && view->cpuFramePending();
    });
}

void MainWindow::waitForCpuFrames() {
    // CPU views draw on worker threads; a picture of the window waits for their frames (a few
    // seconds at most for the largest volumes on two cores), answering events meanwhile.
    constexpr int kLongestWaitMs = 120000;
    QElapsedTimer waited;
    waited.start();
    while (cpuFramesPending() && waited.elapsed() < kLongestWaitMs) {
        QEventLoop loop;
        QTimer::singleShot(20, &loop, &QEventLoop::quit);
        loop.exec();
    }
}

bool MainWindow::saveScreenshot(const QString& path) {
    waitForCpuFrames();
    if (!grab().save(path)) {
        warn(tr("Cannot save screenshot"),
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

bool MainWindow::maybeSave() {
    if (!m_document->isModified()) {
        return true;
    }
    const auto answer = QMessageBox::question(
        this, tr("Unsaved changes"), tr("The scene has unsaved changes. Save them first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        return save();
    }
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
}

void MainWindow::rememberRecent(const QString& path) {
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

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    for (const QString& path : recent) {
        m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave()) {
                openScene(path);
            }
        });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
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
    m_downsampled->setText(note.isEmpty() ? QString() : tr("Volume %1").arg(note));
    m_downsampled->setVisible(!note.isEmpty());
}

}  // namespace voxscope::ui
