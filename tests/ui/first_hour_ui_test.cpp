// What a new user reads in the window: node names, the letters on the views' edges.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <cstring>
#include <string>

#include "shown_window.h"
#include "test_files.h"
#include "ui/document/scene_document.h"
#include "ui/document/volume_facts.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/properties_panel.h"
#include "ui/shell/help_menu.h"
#include "ui/views/orientation_overlay.h"

namespace voxscope::ui {
namespace {

TEST(VolumeName, AFilesNameLosesItsExtensionTheCompressedOnesBoth) {
    EXPECT_EQ(volumeName("/data/KmeansTest_T1.nii.gz"), "KmeansTest_T1");
    EXPECT_EQ(volumeName("/data/example4d.nii"), "example4d");
    EXPECT_EQ(volumeName("/data/cthead-signed.mhd"), "cthead-signed");
    EXPECT_EQ(volumeName("/data/head.raw.gz"), "head");
    EXPECT_EQ(volumeName("phantom:marschner-lobb:16"), "phantom:marschner-lobb:16");
}

TEST(VolumeName, AFoldersNameStaysWholeDotsAndAll) {
    QTemporaryDir scratch;
    ASSERT_TRUE(scratch.isValid());
    ASSERT_TRUE(QDir(scratch.path()).mkdir("MR.1.2"));
    EXPECT_EQ(volumeName(scratch.filePath("MR.1.2")), "MR.1.2");
    EXPECT_EQ(volumeName(scratch.filePath("MR.1.2") + "/"), "MR.1.2");
}

// On a white slice the yellow letters alone are nearly white on white: each has a dark outline,
// so pixels darker than any part of the yellow must lie around it.
TEST(EdgeLetters, OnABrightSliceTheLettersHaveADarkOutline) {
    QImage image(200, 160, QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        drawEdgeLetters(painter, image.size(), {"R", "L", "A", "P"}, 8);
    }
    int dark = 0, yellow = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            dark += c.red() < 90 && c.green() < 90 && c.blue() < 90;
            yellow += c.red() > 220 && c.green() > 200 && c.blue() < 150;
        }
    }
    EXPECT_GT(yellow, 4 * 10);  // four letters, each some pixels of the letter colour
    // A one-pixel ring round strokes about two pixels wide: without it there is no dark pixel.
    EXPECT_GT(dark, yellow / 2);
}

// A volume stored with left-handed axes stands mirrored (scale x -1): the panel showed "0.001"
// (the scale box's minimum), and the next edit of the scale wrote that back.
TEST(PropertiesMirror, AMirroredAxisShowsAsAMirrorAndSurvivesAnEditOfTheScale) {
    SceneDocument document;
    core::Transform mirrored;
    mirrored.scale = {-1.0f, 1.0f, 1.0f};
    const core::NodeId id = document.addNode(core::NodeKind::Volume, "example4d", mirrored);
    PropertiesPanel panel(document);
    document.select(id);
    EXPECT_DOUBLE_EQ(panel.transformBox(2, 0)->value(), 1.0);
    EXPECT_TRUE(panel.mirrorBox(0)->isChecked());
    EXPECT_FALSE(panel.mirrorBox(1)->isChecked());

    panel.transformBox(2, 1)->setValue(2.0);
    EXPECT_EQ(document.scene().node(id).transform.scale, glm::vec3(-1.0f, 2.0f, 1.0f));
    panel.transformBox(2, 0)->setValue(3.0);  // the size of a mirrored axis
    EXPECT_EQ(document.scene().node(id).transform.scale, glm::vec3(-3.0f, 2.0f, 1.0f));
    panel.mirrorBox(0)->click();
    EXPECT_EQ(document.scene().node(id).transform.scale, glm::vec3(3.0f, 2.0f, 1.0f));
    document.undoStack().undo();  // the click: one step of its own
    EXPECT_TRUE(panel.mirrorBox(0)->isChecked());
    EXPECT_EQ(document.scene().node(id).transform.scale, glm::vec3(-3.0f, 2.0f, 1.0f));
}

class FirstHourWindowTest : public testing::Test {
protected:
    void SetUp() override { m_window = test::showMainWindow({1600, 1000}); }
    void TearDown() override { test::closeWithoutAsking(m_window); }
    SceneDocument& document() { return m_window->document(); }

    QAction* addMenuAction(const QString& text) const {
        return test::menuAction(*m_window, "&Add", text);
    }
    static glm::mat4 cameraOf(const ViewportWidget& view) {
        return view.camera().projectionMatrix(view.aspect()) * view.camera().viewMatrix();
    }

    std::unique_ptr<MainWindow> m_window;
};

TEST_F(FirstHourWindowTest, SelectingNothingResizesNeitherTheDocksNorTheViews) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    QTest::qWait(100);  // the layout settled
    auto* dock = m_window->findChild<QDockWidget*>("propertiesDock");
    ASSERT_NE(dock, nullptr);
    ASSERT_NE(document().selected(), core::kNoNode);
    const QSize dockSize = dock->size();
    const QSize viewSize = m_window->viewport(1)->size();
    document().select(core::kNoNode);
    QTest::qWait(100);
    EXPECT_EQ(dock->size(), dockSize);
    EXPECT_EQ(m_window->viewport(1)->size(), viewSize);
}

// A view that shows the new node whole keeps its camera (what was under the pointer stays
// there); one that does not is framed on the scene, so that the node is seen.
TEST_F(FirstHourWindowTest, AddingAPrimitiveMovesOnlyTheCamerasThatDoNotShowIt) {
    addMenuAction("Cube")->trigger();
    ViewportWidget* perspective = m_window->viewport(0);
    ViewportWidget* top = m_window->viewport(1);
    perspective->camera().frame(glm::vec3(0.0f), 6.0f, perspective->aspect());  // room around
    top->camera().frame(glm::vec3(0.0f), 0.3f, top->aspect());  // the cube's middle only
    const glm::mat4 perspectiveBefore = cameraOf(*perspective);
    const glm::mat4 topBefore = cameraOf(*top);
    addMenuAction("Sphere")->trigger();
    ASSERT_EQ(document().scene().size(), 2u);
    EXPECT_EQ(cameraOf(*perspective), perspectiveBefore);
    EXPECT_NE(cameraOf(*top), topBefore);
}

// A NIfTI file of two 2 x 2 x 2 volumes (uint8, 1 mm, scanner sform: RAS along the axes).
std::filesystem::path writeTwoVolumeNifti(const test::ScratchDir& dir) {
    std::string header(352, '\0');
    const auto put = [&](std::size_t at, auto value) {
        std::memcpy(header.data() + at, &value, sizeof value);
    };
    put(0, std::int32_t{348});
    const std::int16_t dim[8] = {4, 2, 2, 2, 2, 1, 1, 1};
    std::memcpy(header.data() + 40, dim, sizeof dim);
    put(70, std::int16_t{2});  // DT_UNSIGNED_CHAR
    put(72, std::int16_t{8});  // bitpix
    const float pixdim[8] = {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    std::memcpy(header.data() + 76, pixdim, sizeof pixdim);
    put(108, 352.0f);           // vox_offset
    put(254, std::int16_t{1});  // sform_code: scanner
    const float rows[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    std::memcpy(header.data() + 280, rows, sizeof rows);
    std::memcpy(header.data() + 344, "n+1", 4);
    std::string voxels(16, '\0');
    for (std::size_t i = 0; i < voxels.size(); ++i) {
        voxels[i] = char(10 * i);
    }
    return dir.write("twice.nii", header + voxels);
}

// The command line's info says a 4D file shows its first volume; the window must say it too.
TEST_F(FirstHourWindowTest, AFourDimensionalFileSaysThatOnlyItsFirstVolumeIsShown) {
    const test::ScratchDir dir;
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume(QString::fromStdString(writeTwoVolumeNifti(dir).string()));
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().scene().node(document().volumeNode()).name, "twice");
    const QString note = "4D file: the first of its 2 volumes is shown";
    EXPECT_TRUE(m_window->windowTitle().contains(note)) << m_window->windowTitle().toStdString();
    EXPECT_EQ(m_window->properties()->volumeFact(3), note);
}

// On a 1024 x 700 screen the window must fit whole (before, its docks' least height was more
// than the screen's, and the status bar lay over the clip plane's rows) and leave the views a
// usable size; what does not fit in a dock scrolls.
TEST_F(FirstHourWindowTest, OnA1024By700ScreenTheWindowFitsAndTheViewsKeepAUsableSize) {
    m_window->fitTo({1024, 700});
    QTest::qWait(100);
    EXPECT_LE(m_window->minimumSizeHint().height(), 700);
    EXPECT_LE(m_window->minimumSizeHint().width(), 1024);
    EXPECT_EQ(m_window->size(), QSize(1024, 700));
    auto* transfer = m_window->findChild<QDockWidget*>("transferFunctionDock");
    for (const char* name : {"sceneDock", "propertiesDock", "renderSettingsDock"}) {
        EXPECT_TRUE(m_window->tabifiedDockWidgets(transfer).contains(
            m_window->findChild<QDockWidget*>(name)))
            << name;
    }
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        EXPECT_GE(m_window->viewport(i)->width(), 300) << i;
        EXPECT_GE(m_window->viewport(i)->height(), 260) << i;
    }
}

// Every key a menu or the toolbar has is on the page, under its menu's path; so are the keys
// over the views, and F1 opens it.
TEST_F(FirstHourWindowTest, TheKeyboardPageListsEveryShortcutOfTheMenusAndTheToolbar) {
    const QString page = keyboardAndMousePage(*m_window);
    std::vector<const QAction*> actions;
    std::vector<const QMenu*> menus;
    for (const QAction* top : m_window->menuBar()->actions()) {
        menus.push_back(top->menu());
    }
    while (!menus.empty()) {
        const QMenu* menu = menus.back();
        menus.pop_back();
        for (const QAction* action : menu->actions()) {
            action->menu() ? menus.push_back(action->menu()) : actions.push_back(action);
        }
    }
    for (const QToolBar* toolbar : m_window->findChildren<QToolBar*>()) {
        for (const QAction* action : toolbar->actions()) {
            actions.push_back(action);
        }
    }
    int listed = 0;
    for (const QAction* action : actions) {
        for (const QKeySequence& key : action->shortcuts()) {
            const QString text = key.toString(QKeySequence::NativeText).toHtmlEscaped();
            EXPECT_TRUE(page.contains("<b>" + text + "</b>")) << text.toStdString();
            ++listed;
        }
    }
    EXPECT_GE(listed, 20);  // File, Edit, the tools, View and Look from have that many
    EXPECT_TRUE(page.contains("Edit &gt; Undo")) << "the undo action by its fixed name";
    EXPECT_TRUE(page.contains("Tools &gt; Move")) << "a tool, without its \"(W)\"";
    EXPECT_TRUE(page.contains("Slice window: CT bone"));
    EXPECT_TRUE(page.contains("Look from Posterior (back)"));
    EXPECT_TRUE(page.contains("View &gt; Look from &gt; Anterior (front)"));

    QKeySequence help(QKeySequence::HelpContents);
    QTest::keySequence(m_window.get(), help);
    QTest::qWait(50);
    auto* dialog = m_window->findChild<QDialog*>("keyboardAndMouseDialog");
    ASSERT_NE(dialog, nullptr);
    EXPECT_TRUE(dialog->isVisible());
    dialog->close();
}

TEST(HelpAbout, NamesTheVersionsOfQtTheDriverItkAndGdcm) {
    const QString about = aboutText("llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_TRUE(about.contains(QString::fromLatin1(qVersion())));
    EXPECT_TRUE(about.contains("llvmpipe (LLVM 15.0.6, 256 bits)"));
    for (const char* library : {"ITK", "GDCM"}) {
        const QRegularExpression version(QString("%1</td><td>\\d+\\.\\d+").arg(library));
        EXPECT_TRUE(about.contains(version)) << library << ": " << about.toStdString();
    }
    EXPECT_TRUE(aboutText({}).contains("the views draw on the CPU"));
}

}  // namespace
}  // namespace voxscope::ui
