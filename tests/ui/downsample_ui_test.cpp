// A volume larger than the GPU can hold is not cut silently (volume_fit.h): the user is told,
// and offered a downsampled copy that the window title and the status bar mark as such. The
// limit comes from VOXSCOPE_MAX_3D_TEXTURE_SIZE / VOXSCOPE_GPU_MEMORY_MB (render/gpu_limits.h),
// since llvmpipe's own (2048 a side) takes a volume too large for a test.
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QMessageBox>
#include <QOpenGLWidget>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/volume/downsample.h"
#include "modal_answerer.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/views/gl_surface.h"

namespace voxscope::ui {
namespace {

using test::ModalAnswerer;

// A 64 x 40 x 10 8-bit raw file, spacing 1 1 2, voxel (x, y, z) = (x + 3y + 7z) mod 256.
std::string rampRawFile() {
    std::string bytes = "64 40 10\n1 1 2\n";
    for (int z = 0; z < 10; ++z) {
        for (int y = 0; y < 40; ++y) {
            for (int x = 0; x < 64; ++x) {
                bytes.push_back(char((x + 3 * y + 7 * z) % 256));
            }
        }
    }
    return bytes;
}

void writeFile(const QString& path, const std::string& bytes) {
    std::ofstream(path.toStdString(), std::ios::binary)
        .write(bytes.data(), std::streamsize(bytes.size()));
}

// A 512 x 512 x 128 8-bit raw file (32 MiB) of a pattern that is not flat, so its gradients
// are work like a scan's.
void writeLargeRawFile(const QString& path) {
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << "512 512 128\n1 1 1\n";
    std::vector<char> slice(512 * 512);
    for (int z = 0; z < 128; ++z) {
        for (std::size_t i = 0; i < slice.size(); ++i) {
            slice[i] = char((i % 512 + 3 * (i / 512) + 5 * std::size_t(z)) % 251);
        }
        out.write(slice.data(), std::streamsize(slice.size()));
    }
}

// For people to look at, in the build's test-output folder (not compared).
void savePicture(const QImage& picture, const char* name) {
    const auto folder = std::filesystem::path(VOXSCOPE_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(folder);
    EXPECT_TRUE(picture.save(QString::fromStdString((folder / name).string())));
}

class DownsampleUiTest : public testing::Test {
protected:
    void SetUp() override { m_window = test::showMainWindow({1400, 1000}); }
    void TearDown() override {
        qunsetenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE");
        qunsetenv("VOXSCOPE_GPU_MEMORY_MB");
        test::closeWithoutAsking(m_window);
    }

    // Through the same code path as Add > Volume (the file dialog bypassed), then waits.
    void openVolume(const QString& source) {
        QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
        m_window->openVolume(source);
        ASSERT_TRUE(finished.wait(30000));
    }

    SceneDocument& document() { return m_window->document(); }
    QLabel* statusLabel() { return m_window->statusBar()->findChild<QLabel*>("downsampledLabel"); }

    std::unique_ptr<MainWindow> m_window;
};

// A load that ends before its progress dialog's 400 ms are up must not have that dialog come
// back over the question that follows: window-modal, it would cover the question (and, in
// this test's ModalAnswerer, which leaves progress dialogs alone, hang it: seen once in CI).
TEST_F(DownsampleUiTest, NoProgressDialogComesBackOverTheQuestion) {
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("ramp.raw");
    writeFile(path, rampRawFile());  // 25 KiB: read long before 400 ms
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "32");
    bool progressShown = false, answered = false;
    QElapsedTimer sinceQuestion;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        for (QWidget* widget : QApplication::topLevelWidgets()) {
            progressShown =
                progressShown || (qobject_cast<QProgressDialog*>(widget) && widget->isVisible());
        }
        auto* question = m_window->findChild<QMessageBox*>("downsampleDialog");
        if (!question || !question->isVisible() || answered) {
            return;
        }
        if (!sinceQuestion.isValid()) {
            sinceQuestion.start();
        } else if (sinceQuestion.elapsed() > 800) {  // past the progress dialog's 400 ms
            question->findChild<QPushButton*>("loadDownsampledButton")->click();
            answered = true;
        }
    });
    poll.start(20);
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume(path);
    // What the window's 50 ms progress poll does when the read has not begun yet (seen under
    // load): setValue(0) starts the dialog's own timer to show itself after 400 ms.
    auto* progress = m_window->findChild<QProgressDialog*>();
    ASSERT_NE(progress, nullptr);
    progress->setValue(0);
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_TRUE(answered);
    EXPECT_FALSE(progressShown);
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(32, 20, 10));
}

TEST_F(DownsampleUiTest, AVolumeOverTheSideLimitIsOfferedAsAMarkedDownsampledCopy) {
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("ramp.raw");
    writeFile(path, rampRawFile());
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "32");
    ModalAnswerer answerer(ModalAnswerer::pressNamed("loadDownsampledButton"));
    openVolume(path);

    // The user was told, with the dims against the limit.
    ASSERT_EQ(answerer.seen().size(), 1u);
    const test::SeenDialog& dialog = answerer.seen().front();
    EXPECT_EQ(dialog.objectName, "downsampleDialog");
    EXPECT_TRUE(dialog.text.contains("ramp.raw is 64x40x10 voxels of 8 bits"))
        << dialog.text.toStdString();
    EXPECT_TRUE(dialog.text.contains("more than 32 voxels a side")) << dialog.text.toStdString();
    EXPECT_TRUE(dialog.text.contains("Free GPU memory:")) << dialog.text.toStdString();
    EXPECT_TRUE(dialog.text.contains("downsampled 2x2x1")) << dialog.text.toStdString();
    EXPECT_TRUE(dialog.text.contains("32x20x10 voxels")) << dialog.text.toStdString();
    savePicture(dialog.picture, "downsample-dialog.png");

    // The copy: half along x and y, the box filter's means, the same physical box.
    const LoadedVolume& loaded = document().loadedVolume();
    ASSERT_TRUE(loaded.volume);
    const core::Volume& copy = *loaded.volume;
    EXPECT_EQ(copy.dims(), glm::ivec3(32, 20, 10));
    EXPECT_EQ(copy.spacing(), glm::vec3(2.0f, 2.0f, 2.0f));
    EXPECT_EQ(loaded.factors, glm::ivec3(2, 2, 1));
    EXPECT_EQ(loaded.sourceDims, glm::ivec3(64, 40, 10));
    // Voxel (5, 7, 3) averages x = 10, 11 and y = 14, 15 at z = 3: 10.5 + 3 * 14.5 + 21 = 75.
    EXPECT_EQ(copy.at(5, 7, 3), 75);
    // Its histogram and gradients came with it from the loader's thread.
    EXPECT_EQ(loaded.histogram.total(), copy.voxelCount());
    ASSERT_TRUE(loaded.gradients);
    EXPECT_EQ(loaded.gradients->dims(), copy.dims());
    const core::NodeId node = document().volumeNode();
    ASSERT_NE(node, core::kNoNode);
    EXPECT_EQ(document().scene().node(node).boxExtent, glm::vec3(1.0f, 40.0f / 64, 20.0f / 64));

    // Marked in the title and in a permanent status-bar label.
    const QString note = "downsampled 2x2x1: 64x40x10 -> 32x20x10";
    EXPECT_TRUE(m_window->windowTitle().contains("(" + note + ")"))
        << m_window->windowTitle().toStdString();
    ASSERT_NE(statusLabel(), nullptr);
    EXPECT_TRUE(statusLabel()->isVisible());
    EXPECT_EQ(statusLabel()->text(), "Volume " + note);
    QTest::qWait(300);  // the viewports draw the copy
    savePicture(m_window->grab().toImage(), "downsampled-window.png");

    // A scene without the volume no longer carries the mark.
    document().removeNode(node);
    EXPECT_FALSE(m_window->windowTitle().contains("downsampled"));
    EXPECT_FALSE(statusLabel()->isVisible());
    document().undoStack().undo();
    EXPECT_TRUE(m_window->windowTitle().contains(note));
}

// The copy is made on the loader's thread, not the GUI's: while it is made, a timer on the GUI
// thread sees the phase part-way (progress strictly between 0 and 1), which it could not if the
// GUI thread did the work. The full-size volume got no histogram or gradients (the copy
// replaces it), and the copy arrives with both. One finished() at the end of it all.
TEST_F(DownsampleUiTest, TheCopyIsMadeOnTheLoadersThreadAndArrivesWithItsGradients) {
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("large.raw");
    writeLargeRawFile(path);
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "256");
    VolumeLoader* loader = m_window->volumeLoader();
    bool fullSizeHadGradients = true;
    std::uint64_t fullSizeHistogramTotal = 1;
    std::vector<double> progressSeen;
    QElapsedTimer copyTime;
    QObject observer;  // after what its lambdas capture: it and its connections go first
    QObject::connect(loader, &VolumeLoader::tooLarge, &observer,
                     [&](const LoadedVolume& volume, glm::ivec3) {
                         fullSizeHadGradients = volume.gradients != nullptr;
                         fullSizeHistogramTotal = volume.histogram.total();
                     });
    QTimer sampler;
    QObject::connect(&sampler, &QTimer::timeout, &observer, [&] {
        if (loader->isRunning() && loader->isDownsampling()) {
            if (progressSeen.empty()) {
                copyTime.start();
            }
            progressSeen.push_back(loader->progress());
        }
    });
    sampler.start(1);
    QSignalSpy finished(loader, &VolumeLoader::finished);
    ModalAnswerer answerer(ModalAnswerer::pressNamed("loadDownsampledButton"));
    m_window->openVolume(path);
    ASSERT_TRUE(finished.wait(60000));
    const qint64 copyMs = copyTime.isValid() ? copyTime.elapsed() : -1;
    sampler.stop();
    QTest::qWait(100);
    EXPECT_EQ(finished.count(), 1);

    EXPECT_EQ(answerer.seen().size(), 1u);
    EXPECT_FALSE(fullSizeHadGradients);
    EXPECT_EQ(fullSizeHistogramTotal, 0u);
    const auto partWay = std::count_if(progressSeen.begin(), progressSeen.end(),
                                       [](double p) { return p > 0.0 && p < 1.0; });
    std::printf("the GUI thread ran %zu times in the %lld ms of the copy, %td of them part-way\n",
                progressSeen.size(), static_cast<long long>(copyMs), partWay);
    EXPECT_GT(partWay, 0);

    const LoadedVolume& loaded = document().loadedVolume();
    ASSERT_TRUE(loaded.volume);
    EXPECT_EQ(loaded.volume->dims(), glm::ivec3(256, 256, 128));
    EXPECT_EQ(loaded.factors, glm::ivec3(2, 2, 1));
    EXPECT_EQ(loaded.histogram.total(), loaded.volume->voxelCount());
    ASSERT_TRUE(loaded.gradients);
    EXPECT_EQ(loaded.gradients->dims(), loaded.volume->dims());
}

// Cancel while the copy is made (the progress dialog's Cancel calls the same cancel()): the
// current volume and the scene stay as they were.
TEST_F(DownsampleUiTest, CancelWhileTheCopyIsMadeKeepsTheCurrentVolume) {
    openVolume("phantom:marschner-lobb:16");
    const std::shared_ptr<const core::Volume> before = document().loadedVolume().volume;
    ASSERT_TRUE(before);
    const int undoSteps = document().undoStack().count();
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("large.raw");
    writeLargeRawFile(path);
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "256");
    VolumeLoader* loader = m_window->volumeLoader();
    QObject observer;
    // Connected after the window's own slot, which has answered and started the copy by now.
    QObject::connect(loader, &VolumeLoader::tooLarge, &observer, [loader] { loader->cancel(); });
    int loadedCount = 0;
    QObject::connect(loader, &VolumeLoader::loaded, &observer, [&] { ++loadedCount; });
    QSignalSpy cancelled(loader, &VolumeLoader::cancelled);
    ModalAnswerer answerer(ModalAnswerer::pressNamed("loadDownsampledButton"));
    openVolume(path);
    EXPECT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(cancelled.count(), 1);
    EXPECT_EQ(loadedCount, 0);
    EXPECT_EQ(document().loadedVolume().volume, before);
    EXPECT_EQ(document().undoStack().count(), undoSteps);
    EXPECT_FALSE(statusLabel()->isVisible());
}

TEST_F(DownsampleUiTest, CancelKeepsTheCurrentVolumeAndScene) {
    openVolume("phantom:marschner-lobb:16");
    const std::shared_ptr<const core::Volume> before = document().loadedVolume().volume;
    ASSERT_TRUE(before);
    const int undoSteps = document().undoStack().count();
    const QString title = m_window->windowTitle();

    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "32");
    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::Cancel));
    openVolume("phantom:marschner-lobb:48");
    ASSERT_EQ(answerer.seen().size(), 1u);
    EXPECT_TRUE(answerer.seen().front().text.contains("48x48x48"))
        << answerer.seen().front().text.toStdString();

    EXPECT_EQ(document().loadedVolume().volume, before);
    EXPECT_FALSE(document().loadedVolume().isDownsampled());
    EXPECT_EQ(document().undoStack().count(), undoSteps);
    EXPECT_EQ(m_window->windowTitle(), title);
    EXPECT_FALSE(statusLabel()->isVisible());
}

TEST_F(DownsampleUiTest, AVolumeThatFitsOpensAsItIsWithoutAQuestion) {
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "48");
    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::Cancel));
    openVolume("phantom:marschner-lobb:48");
    EXPECT_TRUE(answerer.seen().empty());
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(48));
    EXPECT_FALSE(m_window->windowTitle().contains("downsampled"));
    EXPECT_FALSE(statusLabel()->isVisible());
}

// Where the free memory is known (here: said so by VOXSCOPE_GPU_MEMORY_MB, as a driver with
// GL_NVX_gpu_memory_info would), a volume over 90% of it is too large as well.
TEST_F(DownsampleUiTest, AVolumeOverTheMemoryBudgetIsToldWithTheMemoryFigures) {
    qputenv("VOXSCOPE_GPU_MEMORY_MB", "1");
    ModalAnswerer answerer(ModalAnswerer::pressNamed("loadDownsampledButton"));
    openVolume("phantom:shepp-logan:128");  // 16-bit, 4 MiB
    ASSERT_EQ(answerer.seen().size(), 1u);
    const QString text = answerer.seen().front().text;
    EXPECT_TRUE(text.contains("(4.0 MiB)")) << text.toStdString();
    EXPECT_TRUE(text.contains("more than the 921.6 KiB of GPU memory")) << text.toStdString();
    EXPECT_TRUE(text.contains("1.0 MiB (VOXSCOPE_GPU_MEMORY_MB)")) << text.toStdString();
    EXPECT_FALSE(text.contains("voxels a side")) << text.toStdString();
    const LoadedVolume& loaded = document().loadedVolume();
    ASSERT_TRUE(loaded.volume);
    EXPECT_EQ(loaded.volume->dims(), glm::ivec3(64));
    EXPECT_LE(loaded.volume->byteCount(), std::uint64_t(0.9 * (1 << 20)));
    EXPECT_TRUE(m_window->windowTitle().contains("(downsampled 2x: 128x128x128 -> 64x64x64)"))
        << m_window->windowTitle().toStdString();
}

// The large clinical case of the real data: 70 MB of 16-bit CT on a GPU said to take 256 voxels
// a side.
TEST_F(DownsampleUiTest, TheRealPancreasScanIsHalvedInPlaneOnly) {
    const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / "pancreas16.raw";
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "real data not found at " << path;
    }
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "256");
    ModalAnswerer answerer(ModalAnswerer::pressNamed("loadDownsampledButton"));
    openVolume(QString::fromStdString(path.string()));
    ASSERT_EQ(answerer.seen().size(), 1u);
    const QString text = answerer.seen().front().text;
    EXPECT_TRUE(text.contains("pancreas16.raw is 512x512x134 voxels of 16 bits (67.0 MiB)"))
        << text.toStdString();
    EXPECT_TRUE(text.contains("256x256x134 voxels (16.8 MiB)")) << text.toStdString();
    savePicture(answerer.seen().front().picture, "downsample-dialog-pancreas.png");
    ASSERT_TRUE(document().loadedVolume().volume);
    const core::Volume& copy = *document().loadedVolume().volume;
    EXPECT_EQ(copy.dims(), glm::ivec3(256, 256, 134));
    EXPECT_EQ(copy.type(), core::VoxelType::UInt16);
    EXPECT_NEAR(copy.spacing().x, 2 * 1.0742f, 1e-5);
    EXPECT_NEAR(copy.spacing().z, 3.0f, 1e-6);
    const QString note = "downsampled 2x2x1: 512x512x134 -> 256x256x134";
    EXPECT_TRUE(m_window->windowTitle().contains(note)) << m_window->windowTitle().toStdString();
    EXPECT_EQ(statusLabel()->text(), "Volume " + note);
    QTest::qWait(300);
    savePicture(m_window->grab().toImage(), "downsampled-window-pancreas.png");
}

// Before any viewport has drawn (a window not shown yet), the limits come through a context of
// the application's share group made for the question.
TEST(DownsampleHiddenWindowTest, TheLimitsAreAskedWithoutAViewportContextToo) {
    qputenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "32");
    {
        MainWindow window;
        auto* surface = qobject_cast<GlSurface*>(window.viewport(0)->surface());
        ASSERT_NE(surface, nullptr);
        ASSERT_EQ(surface->canvas()->context(), nullptr);
        ModalAnswerer answerer(ModalAnswerer::pressNamed("loadDownsampledButton"));
        QSignalSpy finished(window.volumeLoader(), &VolumeLoader::finished);
        window.openVolume("phantom:marschner-lobb:48");
        ASSERT_TRUE(finished.wait(30000));
        EXPECT_EQ(answerer.seen().size(), 1u);
        ASSERT_TRUE(window.document().loadedVolume().volume);
        EXPECT_EQ(window.document().loadedVolume().volume->dims(), glm::ivec3(24));
        EXPECT_TRUE(window.windowTitle().contains("(downsampled 2x: 48x48x48 -> 24x24x24)"))
            << window.windowTitle().toStdString();
        window.document().undoStack().setClean();
    }
    qunsetenv("VOXSCOPE_MAX_3D_TEXTURE_SIZE");
}

// `voxscope FILE --screenshot OUT.png`, the real executable, has nobody to answer the question:
// it shows the downsampled copy (marked in the status bar, so the picture shows it), says so in
// one line on stderr, and exits 0.
struct ScreenshotRun {
    bool finished = false;
    int exitCode = -1;
    QString standardError;
};

ScreenshotRun runScreenshot(const QStringList& arguments) {
    QProcess voxscope;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("VOXSCOPE_MAX_3D_TEXTURE_SIZE", "32");
    voxscope.setProcessEnvironment(environment);
    // The limit is the GPU's: OpenGL draws, also over llvmpipe, where the application would
    // otherwise choose the CPU ray caster, which has none.
    voxscope.start(VOXSCOPE_BINARY, QStringList(arguments) << "--renderer"
                                                           << "gpu");
    ScreenshotRun run;
    // A run that waits for an answer fails here instead of hanging the tests.
    run.finished = voxscope.waitForFinished(60000);
    if (!run.finished) {
        voxscope.kill();
        voxscope.waitForFinished(5000);
    }
    run.exitCode = voxscope.exitCode();
    run.standardError = QString::fromUtf8(voxscope.readAllStandardError());
    return run;
}

// Pixels of the status bar's downsampled mark's colour (#b35c00, main_window.cpp).
int markPixels(const QImage& picture) {
    int count = 0;
    for (int y = 0; y < picture.height(); ++y) {
        for (int x = 0; x < picture.width(); ++x) {
            const QColor c = picture.pixelColor(x, y);
            count += std::abs(c.red() - 0xb3) + std::abs(c.green() - 0x5c) + c.blue() < 40;
        }
    }
    return count;
}

TEST(DownsampleScreenshotTest, ATooLargeFileIsShotAsAMarkedDownsampledCopyWithoutAsking) {
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("ramp.raw");
    writeFile(path, rampRawFile());
    const QString picture = scratch.filePath("shot.png");
    const ScreenshotRun run = runScreenshot({path, "--screenshot", picture});
    ASSERT_TRUE(run.finished) << "voxscope waited for an answer";
    EXPECT_EQ(run.exitCode, 0) << run.standardError.toStdString();
    EXPECT_EQ(run.standardError,
              "voxscope: " + path +
                  ": too large for this GPU: it has more than 32 voxels a side "
                  "(GL_MAX_3D_TEXTURE_SIZE); shown as a copy downsampled 2x2x1 (64x40x10 -> "
                  "32x20x10), marked so in the title and the status bar\n");
    const QImage shot(picture);
    ASSERT_FALSE(shot.isNull());
    EXPECT_GT(markPixels(shot), 20) << "no downsampled mark in the status bar";
    savePicture(shot, "downsampled-screenshot.png");
}

// The same unattended run with a file that does not load: the reason on stderr, exit 1, no
// message box waiting for anyone. (Where not even a downsampled copy fits, it ends the same way;
// the environment overrides cannot make a budget that small.)
TEST(DownsampleScreenshotTest, AFileThatFailsToLoadExitsOneWithTheReasonWithoutAsking) {
    const QTemporaryDir scratch;
    const QString path = scratch.filePath("missing.raw");
    const ScreenshotRun run = runScreenshot({path, "--screenshot", scratch.filePath("shot.png")});
    ASSERT_TRUE(run.finished) << "voxscope waited for an answer";
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_TRUE(run.standardError.startsWith("voxscope: " + path + ": "))
        << run.standardError.toStdString();
    EXPECT_EQ(run.standardError.count('\n'), 1) << run.standardError.toStdString();
}

}  // namespace
}  // namespace voxscope::ui
