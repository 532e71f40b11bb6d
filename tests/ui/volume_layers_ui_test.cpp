// A volume node's layer is one whole: opening another volume replaces it in one undo step that
// holds the old layer, data and all, and the new volume starts with defaults of its own, not
// with the cut, mode and function of the volume before it.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <cstdint>
#include <string>

#include "main_window_fixture.h"
#include "test_files.h"

namespace voxscope::ui {
namespace {

class VolumeLayersUiTest : public test::MainWindowTest {
protected:
    // first.raw: 4x3x2 voxels of spacing 1, voxel i (x fastest) holding 10 i, so 0 to 230.
    QString writeFirst() {
        std::string bytes = "4 3 2\n1 1 1\n";
        for (int i = 0; i < 24; ++i) {
            bytes += char(std::uint8_t(10 * i));
        }
        return QString::fromStdString(m_scratch.write("first.raw", bytes).string());
    }
    // second.raw: 2x2x2 voxels of 200, spacing 2.
    QString writeSecond() {
        const std::string bytes = "2 2 2\n2 2 2\n" + std::string(8, char(200));
        return QString::fromStdString(m_scratch.write("second.raw", bytes).string());
    }

    static core::TransferFunction redFunction() {
        core::TransferFunction function;
        for (int i = 0; i < core::kTransferEntryCount; ++i) {
            function.setEntry(i, {1.0f, 0.0f, 0.0f, 0.5f});
        }
        return function;
    }

    const core::SceneNode& volumeNode() { return document().scene().node(document().volumeNode()); }

    test::ScratchDir m_scratch;
};

TEST_F(VolumeLayersUiTest, UndoPastOpenVolumeThenSaveReopensThePreviousVolumeWhole) {
    openVolume(writeFirst());
    const core::NodeId node = document().volumeNode();
    core::Transform moved;
    moved.translation = {0.5f, -0.25f, 0.125f};
    moved.scale = glm::vec3(2.0f);
    document().setTransform(node, moved);
    document().rename(node, "knee");
    document().setTransferFunction(redFunction(), "red");

    openVolume(writeSecond());
    ASSERT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(2));
    document().undoStack().undo();
    // The first volume's voxels with its own node and function, at once.
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(4, 3, 2));
    EXPECT_EQ(document().volumeSource(), m_scratch.file("first.raw").string().c_str());
    EXPECT_EQ(volumeNode().name, "knee");
    EXPECT_EQ(volumeNode().transform, moved);
    EXPECT_EQ(document().transferFunction(), redFunction());

    // Redo brings the second back whole: its data, its placement, its own function.
    document().undoStack().redo();
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(2));
    EXPECT_EQ(volumeNode().name, "second");
    EXPECT_EQ(volumeNode().transform, core::Transform());
    EXPECT_NE(document().transferFunction(), redFunction());
    document().undoStack().undo();

    const std::string scene = m_scratch.file("knee.scene.json").string();
    document().save(QString::fromStdString(scene), {});
    document().clear();
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    ASSERT_TRUE(m_window->openScene(QString::fromStdString(scene)));
    ASSERT_TRUE(finished.wait(30000));
    const auto& volume = document().loadedVolume().volume;
    ASSERT_TRUE(volume);
    ASSERT_EQ(volume->dims(), glm::ivec3(4, 3, 2));
    EXPECT_EQ(volume->at(0, 0, 0), 0);
    EXPECT_EQ(volume->at(1, 0, 0), 10);
    EXPECT_EQ(volume->at(3, 2, 1), 230);  // voxel 3 + 4 * 2 + 12 * 1 = 23
    EXPECT_EQ(volumeNode().name, "knee");
    EXPECT_EQ(volumeNode().transform, moved);
    EXPECT_EQ(document().transferFunction(), redFunction());
}

TEST_F(VolumeLayersUiTest, AVolumeOpenedAfterACutIsosurfaceStartsUncutInDvr) {
    openVolume(writeFirst());
    core::RenderSettings cut = document().renderSettings();
    cut.crop.low = {0.5f, 0.0f, 0.0f};
    cut.crop.high = {1.0f, 0.25f, 1.0f};
    cut.clip = {true, {1.0f, 0.0f, 0.0f}, 0.25f};
    cut.mode = core::RenderMode::Isosurface;
    cut.isoValue = 120.0f;
    cut.stepVoxels = 0.25f;
    document().setRenderSettings(cut);

    openVolume(writeSecond());
    const core::RenderSettings& fresh = document().renderSettings();
    EXPECT_EQ(fresh.crop, core::CropBox());
    EXPECT_FALSE(fresh.clip.enabled);
    EXPECT_EQ(fresh.clip, core::ClipPlane());
    EXPECT_EQ(fresh.mode, core::RenderMode::DirectVolumeRendering);
    EXPECT_FALSE(fresh.isoValue.has_value());
    // How the user likes pictures drawn is no part of a volume: it stays.
    EXPECT_FLOAT_EQ(fresh.stepVoxels, 0.25f);

    document().undoStack().undo();
    EXPECT_EQ(document().renderSettings(), cut);
}

}  // namespace
}  // namespace voxscope::ui
