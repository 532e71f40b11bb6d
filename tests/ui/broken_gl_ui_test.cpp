// Shaders that do not compile must leave a working application with the reason in the view,
// never a crash. VOXSCOPE_SHADER_DIR points the shader library at a copy of shaders/ with one
// file broken.

#include <gtest/gtest.h>

#include <QAction>
#include <QSignalSpy>
#include <QTest>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/views/viewport_widget.h"

namespace voxscope::ui {
namespace {

class BrokenShaderTest : public testing::Test {
protected:
    // A copy of the shaders with `file` replaced by text that is not GLSL.
    void breakShader(const char* file) {
        m_folder = std::filesystem::temp_directory_path() / "voxscope-broken-shaders";
        std::filesystem::remove_all(m_folder);
        std::filesystem::copy(VOXSCOPE_SOURCE_DIR "/shaders", m_folder);
        std::ofstream(m_folder / file) << "#version 330 core\nthis is not a shader\n";
        setenv("VOXSCOPE_SHADER_DIR", m_folder.c_str(), 1);
    }
    void TearDown() override {
        unsetenv("VOXSCOPE_SHADER_DIR");
        test::closeWithoutAsking(m_window);
        std::filesystem::remove_all(m_folder);
    }
    void showWindow() {
        m_window = test::showMainWindow();
        QTest::qWait(200);
    }

    std::filesystem::path m_folder;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(BrokenShaderTest, ABrokenSceneShaderLeavesAMessageInEveryViewAndAWorkingWindow) {
    breakShader("mesh.frag");
    showWindow();
    for (int i = 0; i < 4; ++i) {
        ViewportWidget* view = m_window->viewport(i);
        view->grabFramebuffer();  // makes sure it has initialised and painted
        EXPECT_TRUE(view->drawError().contains("mesh.frag")) << view->drawError().toStdString();
        EXPECT_TRUE(view->labelText().contains("expected it to compile"));
    }
    // The rest still works: load a volume, undo.
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_TRUE(m_window->document().loadedVolume().volume);
    m_window->viewport(0)->grabFramebuffer();
    m_window->document().undoStack().undo();
}

TEST_F(BrokenShaderTest, ABrokenRayMarcherStillDrawsTheSceneAndSaysWhyTheVolumeIsMissing) {
    breakShader("ray_setup.glsl");
    showWindow();
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    ViewportWidget* view = m_window->viewport(0);
    view->grabFramebuffer();
    EXPECT_TRUE(view->drawError().isEmpty());  // the scene renderer is fine
    // The volume's draw fails and says so.
    EXPECT_TRUE(view->labelText().contains("volume.frag")) << view->labelText().toStdString();
}

}  // namespace
}  // namespace voxscope::ui
