// A scene's volume node shows that scene's volume or nothing: opening a scene lets go of the
// previous volume's data at once, and when the scene's own volume does not load, a warning names
// the scene and the node stays empty, while the scene keeps the volume's path for the next save.
#include <gtest/gtest.h>

#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "core/io/scene_io.h"
#include "modal_answerer.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/transfer_function_panel.h"

namespace voxscope::ui {
namespace {

using test::ModalAnswerer;

class SceneVolumeUiTest : public testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_scratch.isValid());
        m_window = test::showMainWindow();
    }
    void TearDown() override { test::closeWithoutAsking(m_window); }

    SceneDocument& document() { return m_window->document(); }

    // scene.json: one volume node whose volume is `source` (relative: to the scene's folder),
    // with a transfer function that is not the default one.
    QString writeSceneOfVolume(const std::string& source) {
        core::SceneFileContents scene;
        scene.scene.add(core::NodeKind::Volume, "head");
        core::VolumeState volume{source, {}, {}, {}, std::nullopt, {}, {}};
        volume.transferFunction.setEntry(200, {1.0f, 0.5f, 0.25f, 0.75f});
        scene.volume = volume;
        const QString path = m_scratch.filePath("scene.json");
        core::writeScene(path.toStdString(), scene);
        return path;
    }

    QTemporaryDir m_scratch;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(SceneVolumeUiTest, AScenesVolumeThatFailsShowsNoOtherVolumeAndSaysWhichScene) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(document().loadedVolume().volume);
    const QString scenePath = writeSceneOfVolume("missing.raw");
    document().undoStack().setClean();

    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::Ok));
    ASSERT_TRUE(m_window->openScene(scenePath));
    // At once, before the scene's own volume has even been read: not the previous one.
    EXPECT_FALSE(document().loadedVolume().volume);
    ASSERT_TRUE(finished.wait(30000));

    EXPECT_FALSE(document().loadedVolume().volume);
    EXPECT_NE(document().volumeNode(), core::kNoNode);
    ASSERT_EQ(answerer.seen().size(), 1u);
    const QString text = answerer.seen().front().text;
    EXPECT_TRUE(text.startsWith("scene.json: its volume did not load")) << text.toStdString();
    EXPECT_TRUE(text.contains(m_scratch.filePath("missing.raw"))) << text.toStdString();
    EXPECT_EQ(document().volumeSource(), m_scratch.filePath("missing.raw"));

    // Saving keeps the volume's path (relative to where the scene goes) and its transfer
    // function: a re-save must not drop the volume because it could not be read this time.
    ASSERT_TRUE(QDir(m_scratch.path()).mkdir("copies"));
    const QString resaved = m_scratch.filePath("copies/resaved.json");
    document().save(resaved, {});
    const core::SceneFileContents written = core::readScene(resaved.toStdString());
    ASSERT_TRUE(written.volume);
    EXPECT_EQ(written.volume->source, "../missing.raw");
    EXPECT_EQ(written.volume->transferFunction.entry(200), glm::vec4(1.0f, 0.5f, 0.25f, 0.75f));
    EXPECT_EQ(written.scene.size(), 1u);
}

// A scene without a volume lets go of the previous volume's data too (nothing could show it,
// and saving the scene writes no volume).
TEST_F(SceneVolumeUiTest, ASceneWithoutAVolumeKeepsNoneOfThePreviousOne) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    core::SceneFileContents scene;
    scene.scene.add(core::NodeKind::Cube, "cube");
    const QString path = m_scratch.filePath("cubes.json");
    core::writeScene(path.toStdString(), scene);
    document().undoStack().setClean();

    ASSERT_TRUE(m_window->openScene(path));
    EXPECT_FALSE(m_window->volumeLoader()->isRunning());
    EXPECT_FALSE(document().loadedVolume().volume);
    EXPECT_TRUE(document().volumeSource().isEmpty());
    document().save(path, {});
    EXPECT_FALSE(core::readScene(path.toStdString()).volume);
}

// A scene saved with a transfer-function range: when its volume arrives, everything drawn over
// the function's entries (the editor's histogram and axis, the views' classification) must hear
// of it. They did not, and the editor showed no histogram and an axis of 0 to 255.
TEST_F(SceneVolumeUiTest, AScenesVolumeUnderItsSavedRangeIsShownInTheTransferFunctionEditor) {
    core::SceneFileContents scene;
    scene.scene.add(core::NodeKind::Volume, "lobb");
    scene.volume = core::VolumeState{"phantom:marschner-lobb:16",  {}, {}, {},
                                     core::DataRange{20.0, 200.0}, {}, {}};
    const QString path = m_scratch.filePath("ranged.json");
    core::writeScene(path.toStdString(), scene);
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    ASSERT_TRUE(m_window->openScene(path));
    QSignalSpy transferHeard(&document(), &SceneDocument::transferFunctionChanged);
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_GE(transferHeard.count(), 1);
    const TransferFunctionEditor* editor = m_window->transferFunctionPanel()->editor();
    int bars = 0;
    for (int bin = 0; bin < TransferFunctionEditor::kSize; ++bin) {
        bars += editor->barHeight(bin) > 0;
    }
    EXPECT_GT(bars, 100);  // the lobb's values spread over the range
}

}  // namespace
}  // namespace voxscope::ui
