// The automatic first picture and the preset gallery: a volume opened alone starts
// with the automatic function, a scene keeps its own, and the gallery's presets, each shown on
// the volume, apply as one undo step.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/base/input_error.h"
#include "core/io/slicer_presets.h"
#include "core/io/transfer_function_io.h"
#include "core/transfer/auto_transfer.h"
#include "core/volume/histogram.h"
#include "modal_answerer.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/preset_gallery.h"
#include "ui/transfer/preset_thumbnails.h"
#include "ui/transfer/transfer_function_panel.h"
#include "ui/transfer/transfer_presets.h"

namespace voxscope::ui {
namespace {

// A CT-like volume in Hounsfield units, stored as value + 1024 (16-bit): air (-1024 HU) around
// a ball of soft tissue (40 HU) of radius 0.35 of the side with a core of bone (700 HU, radius
// 0.2), all 24 voxels a side.
LoadedVolume ctBall(float boneRadius = 0.2f) {
    const int n = 24;
    auto volume =
        std::make_shared<core::Volume>(glm::ivec3(n), glm::vec3(1.0f), core::VoxelType::UInt16);
    std::span<std::uint16_t> voxels = volume->voxels16();
    for (int z = 0; z < n; ++z) {
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                const float r = glm::length((glm::vec3(x, y, z) + 0.5f) / float(n) - 0.5f);
                const int hu = r < boneRadius ? 700 : (r < 0.35f ? 40 : -1024);
                voxels[volume->index(x, y, z)] = std::uint16_t(hu + 1024);
            }
        }
    }
    volume->updateValueRange();
    volume->setUnits({-1024.0, 1.0});
    LoadedVolume loaded;
    loaded.histogram = core::computeHistogram(*volume, core::defaultValueDomain(*volume));
    loaded.volume = std::move(volume);
    loaded.source = "ct-ball";
    return loaded;
}

core::TransferFunction redFunction() {
    core::TransferFunction function;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        function.setEntry(i, {1.0f, 0.0f, 0.0f, 0.5f});
    }
    return function;
}

// Pixels that differ from the thumbnail's background (the settings' background, black) by more
// than a few levels.
int coloredPixels(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            count += c.red() + c.green() + c.blue() > 12;
        }
    }
    return count;
}

class PresetGalleryTest : public testing::Test {
protected:
    void SetUp() override { m_window = test::showMainWindow({1400, 1000}); }
    void TearDown() override { test::closeWithoutAsking(m_window); }

    SceneDocument& document() { return m_window->document(); }
    TransferFunctionPanel* panel() { return m_window->transferFunctionPanel(); }

    void openVolume(const QString& source) {
        QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
        m_window->openVolume(source);
        ASSERT_TRUE(finished.wait(30000));
        ASSERT_TRUE(document().loadedVolume().volume);
    }

    // Presets... clicked as a person clicks it; the gallery that opens.
    PresetGallery* openGallery() {
        QTest::mouseClick(panel()->presetsButton(), Qt::LeftButton);
        auto* gallery = m_window->findChild<PresetGallery*>();
        EXPECT_TRUE(gallery && gallery->isVisible());
        return gallery;
    }

    // A click on the preset's thumbnail in the gallery's list.
    void clickPreset(PresetGallery& gallery, const QString& name) {
        const int index = gallery.indexOf(name);
        ASSERT_GE(index, 0) << name.toStdString();
        QListWidget* list = gallery.list();
        const QRect rect = list->visualItemRect(list->item(index));
        ASSERT_FALSE(rect.isEmpty());
        QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
    }

    void waitForThumbnails(PresetGallery& gallery) {
        ASSERT_TRUE(QTest::qWaitFor([&] { return !gallery.thumbnails()->isRunning(); }, 60000));
    }

    std::unique_ptr<MainWindow> m_window;
};

// A volume opened alone starts with core's automatic function for it, as `voxscope render
// --tf auto` makes it, not the ramp; opening it is one undo step that brings back the scene's
// earlier volume node and function together.
TEST_F(PresetGalleryTest, AFreshVolumeStartsWithItsAutomaticFunction) {
    openVolume("phantom:marschner-lobb:32");
    const core::Volume& volume = *document().loadedVolume().volume;
    core::AutoTransferLandmarks marks;
    const core::TransferFunction automatic = core::automaticTransferFunction(
        core::computeHistogram(volume, core::defaultValueDomain(volume)), &marks);
    ASSERT_TRUE(marks.hasObject);
    EXPECT_EQ(document().transferFunction(), automatic);
    EXPECT_NE(document().transferFunction(), core::TransferFunction());
    // Below the background's valley everything is clear; the densest entries are the opaque ones.
    EXPECT_EQ(document().transferFunction().entry(marks.backgroundEnd).a, 0.0f);
    EXPECT_FLOAT_EQ(document().transferFunction().entry(255).a, core::kAutoHighOpacity);

    document().setTransferFunction(redFunction(), "red");
    openVolume("phantom:shepp-logan:20");
    const core::Volume& second = *document().loadedVolume().volume;
    EXPECT_EQ(document().transferFunction(), core::automaticTransferFunction(second));
    document().undoStack().undo();
    EXPECT_EQ(document().transferFunction(), redFunction());
}

// The volume the application starts with has the automatic function as its unedited state: no
// undo step, nothing to save.
TEST_F(PresetGalleryTest, TheStartupVolumeHasItAsItsUneditedState) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openStartupVolume("phantom:marschner-lobb:32");
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_EQ(document().transferFunction(),
              core::automaticTransferFunction(*document().loadedVolume().volume));
    EXPECT_EQ(document().undoStack().count(), 0);
    EXPECT_FALSE(document().isModified());
}

// A scene file reopens its volume with its own saved function, never the automatic one.
TEST_F(PresetGalleryTest, AReopenedSceneKeepsItsOwnFunction) {
    openVolume("phantom:marschner-lobb:32");
    document().setTransferFunction(redFunction(), "red");
    const QTemporaryDir scratch;
    const QString scene = scratch.filePath("red.scene.json");
    document().save(scene, {});
    test::fileMenuAction(*m_window, "&New")->trigger();
    ASSERT_EQ(document().transferFunction(), core::TransferFunction());
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    ASSERT_TRUE(m_window->openScene(scene));
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().transferFunction(), redFunction());
}

// CT bone, clicked in the gallery: the function is the preset sampled on the volume's domain in
// Hounsfield units (air clear, the bone's 700 HU at the preset's 0.45) with the preset's
// lighting, and one undo brings back the function and the settings before it.
TEST_F(PresetGalleryTest, APresetAppliesSampledOnTheVolumeAndOneUndoBringsThePreviousBack) {
    document().setVolume(ctBall(), SceneDocument::VolumeArrival::Fresh);
    core::RenderSettings unshaded = document().renderSettings();
    unshaded.shading = false;
    document().setRenderSettings(unshaded);
    const core::TransferFunction before = document().transferFunction();
    const int steps = document().undoStack().count();

    PresetGallery* gallery = openGallery();
    ASSERT_TRUE(gallery);
    clickPreset(*gallery, "CT bone");
    const core::Volume& volume = *document().loadedVolume().volume;
    const core::SlicerVolumeProperty& bone = gallery->preset(gallery->indexOf("CT bone")).property;
    EXPECT_EQ(document().transferFunction(),
              core::sampleSlicerPreset(bone, core::defaultValueDomain(volume), volume.units()));
    // Entry 0 is -1024 HU (air), entry 255 the maximum, 700 HU: a point of the preset.
    EXPECT_EQ(document().transferFunction().entry(0).a, 0.0f);
    EXPECT_FLOAT_EQ(document().transferFunction().entry(255).a, 0.45f);
    EXPECT_TRUE(document().renderSettings().shading);
    EXPECT_FLOAT_EQ(document().renderSettings().phong.ambient, 0.2f);
    EXPECT_FLOAT_EQ(document().renderSettings().phong.shininess, 20.0f);
    EXPECT_EQ(document().undoStack().count(), steps + 1);

    EXPECT_EQ(gallery->list()->currentRow(), gallery->indexOf("CT bone"));
    EXPECT_EQ(gallery->list()->selectedItems().size(), 1);

    document().undoStack().undo();
    EXPECT_EQ(document().transferFunction(), before);
    EXPECT_EQ(document().renderSettings(), unshaded);
    EXPECT_TRUE(gallery->list()->selectedItems().isEmpty());  // no longer CT bone's function

    // The ramp entry gives the default ramp back whole, as one step.
    clickPreset(*gallery, "Ramp (default)");
    EXPECT_EQ(document().transferFunction(), core::TransferFunction());
}

// MR default is in fractions of the domain: its points land on the same entries whatever the
// volume's values (0.12 of the way: still clear; the top: 0.4).
TEST_F(PresetGalleryTest, MrDefaultSpansTheVolumesOwnRange) {
    openVolume("phantom:marschner-lobb:32");
    PresetGallery* gallery = openGallery();
    ASSERT_TRUE(gallery);
    clickPreset(*gallery, "MR default");
    EXPECT_EQ(document().transferFunction().entry(30).a, 0.0f);  // 30 / 255 < 0.12
    EXPECT_FLOAT_EQ(document().transferFunction().entry(255).a, 0.4f);
}

// The thumbnails are pictures of the volume: not blank, different for two volumes, and
// different for two presets on one volume.
TEST_F(PresetGalleryTest, ThumbnailsShowTheCurrentVolume) {
    document().setVolume(ctBall(0.2f), SceneDocument::VolumeArrival::Fresh);
    PresetGallery* gallery = openGallery();
    ASSERT_TRUE(gallery);
    waitForThumbnails(*gallery);
    const int bone = gallery->indexOf("CT bone");
    const int soft = gallery->indexOf("CT soft tissue");
    const QImage boneFirst = gallery->thumbnail(bone);
    ASSERT_EQ(boneFirst.size(), QSize(PresetThumbnails::kSize, PresetThumbnails::kSize));
    const int kSide = PresetThumbnails::kSize;
    EXPECT_GT(coloredPixels(boneFirst), kSide * kSide / 30);  // the bone core, ~7 % of it
    EXPECT_NE(boneFirst, gallery->thumbnail(soft));
    std::printf("%d thumbnails of 24^3 in %.1f ms\n", gallery->presetCount(),
                gallery->thumbnails()->lastMilliseconds());

    // A larger bone core: a new volume, new thumbnails, and more of CT bone's picture coloured.
    document().setVolume(ctBall(0.3f), SceneDocument::VolumeArrival::Fresh);
    ASSERT_TRUE(gallery->thumbnail(bone).isNull());  // the old ones are gone at once
    waitForThumbnails(*gallery);
    const QImage boneSecond = gallery->thumbnail(bone);
    EXPECT_NE(boneFirst, boneSecond);
    EXPECT_GT(coloredPixels(boneSecond), coloredPixels(boneFirst));
}

// Load Slicer presets.xml: its presets join the gallery and apply like the others; a file
// that is no presets.xml is refused with a message and changes nothing.
TEST_F(PresetGalleryTest, ALoadedSlicerFileAddsItsPresets) {
    document().setVolume(ctBall(), SceneDocument::VolumeArrival::Fresh);
    PresetGallery* gallery = openGallery();
    ASSERT_TRUE(gallery);
    const int builtIn = gallery->presetCount();
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("mine.xml");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"(<MRML><VolumeProperty name="All red" scalarOpacity="4 -1024 0.25 3071 0.25"
                  colorTransfer="8 -1024 1 0 0 3071 1 0 0"/></MRML>)");
    file.close();
    ASSERT_TRUE(gallery->loadPresetFile(path));
    ASSERT_EQ(gallery->presetCount(), builtIn + 1);
    EXPECT_EQ(gallery->list()->count(), builtIn + 1);
    clickPreset(*gallery, "All red");
    EXPECT_EQ(document().transferFunction().entry(100), glm::vec4(1.0f, 0.0f, 0.0f, 0.25f));

    const QString bad = scratch.filePath("bad.xml");
    QFile badFile(bad);
    ASSERT_TRUE(badFile.open(QIODevice::WriteOnly));
    badFile.write("<MRML><VolumeProperty name=\"x\"/></MRML>");
    badFile.close();
    test::ModalAnswerer answerer(test::ModalAnswerer::press(QMessageBox::Ok));
    EXPECT_FALSE(gallery->loadPresetFile(bad));
    EXPECT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(gallery->presetCount(), builtIn + 1);
}

// Voxscope's own presets parse (they are built in) and are the five the gallery promises.
TEST(TransferPresetOption, VoxscopesPresetsAreBuiltIn) {
    std::vector<QString> names;
    for (const TransferPreset& preset : builtInPresets()) {
        names.push_back(preset.name);
    }
    EXPECT_EQ(names, (std::vector<QString>{"Automatic", "Ramp (default)", "CT bone",
                                           "CT soft tissue", "CT lung", "MR default", "Micro-CT"}));
}

// `voxscope FILE --tf F.json --screenshot OUT.png`, the real executable: the picture shows the
// function given (green where the ball is), not the one a fresh volume arrives with (before,
// the arrival replaced --tf with the ramp: a grey ball).
TEST(StartupTransferFunction, TheFunctionGivenIsTheOneTheWindowShows) {
    const QTemporaryDir scratch;
    const QString raw = scratch.filePath("ball.raw");
    {
        std::ofstream out(raw.toStdString(), std::ios::binary);
        out << "24 24 24\n1 1 1\n";
        for (int i = 0; i < 24 * 24 * 24; ++i) {
            const glm::vec3 p = glm::vec3(i % 24, i / 24 % 24, i / 576) + 0.5f - 12.0f;
            out.put(char(glm::length(p) < 9.0f ? 200 : 0));
        }
    }
    core::TransferFunction green;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        green.setEntry(i, i < 100 ? glm::vec4(0.0f) : glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
    }
    const QString tf = scratch.filePath("green.json");
    core::writeTransferFunction(tf.toStdString(), green, "green");
    const QString picture = scratch.filePath("shot.png");
    QProcess voxscope;
    voxscope.start(VOXSCOPE_BINARY, {raw, "--tf", tf, "--screenshot", picture});
    ASSERT_TRUE(voxscope.waitForFinished(60000));
    EXPECT_EQ(voxscope.exitCode(), 0) << voxscope.readAllStandardError().toStdString();
    const QImage shot(picture);
    ASSERT_FALSE(shot.isNull());
    int greenPixels = 0;
    for (int y = 0; y < shot.height(); ++y) {
        for (int x = 0; x < shot.width(); ++x) {
            const QColor c = shot.pixelColor(x, y);
            greenPixels += c.green() > 60 && c.green() > 2 * c.red() && c.green() > 2 * c.blue();
        }
    }
    // Four views of a ball some 100 pixels across; the editor's green curve alone is ~500.
    std::printf("%d green pixels in the window\n", greenPixels);
    EXPECT_GT(greenPixels, 4000);
}

}  // namespace
}  // namespace voxscope::ui
