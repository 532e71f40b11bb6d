// Where OpenGL 3.3 is missing the views draw on the CPU (ui/shell/opengl_support.h,
// ui/views/cpu_surface.h): the same scene, volume and settings, and the same picture as the OpenGL
// views give.
//
// The OpenGlMissing tests are run by their own CTest entries with the driver made to lack
// OpenGL 3.3 (MESA_GL_VERSION_OVERRIDE=3.0) or the platform made to lack OpenGL altogether
// (QT_XCB_GL_INTEGRATION=none); in the main run, where OpenGL works, they skip.
#include <gtest/gtest.h>

#include <QLabel>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/base/image.h"
#include "grabbed_image.h"
#include "image_compare.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/shell/opengl_support.h"
#include "ui/views/cpu_surface.h"
#include "ui/views/view_surface.h"

namespace voxscope::ui {
namespace {

void savePicture(const QImage& picture, const char* name) {
    const auto folder = std::filesystem::path(VOXSCOPE_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(folder);
    EXPECT_TRUE(picture.save(QString::fromStdString((folder / name).string())));
}

void openVolume(MainWindow& window, const QString& source) {
    QSignalSpy finished(window.volumeLoader(), &VolumeLoader::finished);
    window.openVolume(source);
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(window.document().loadedVolume().volume);
}

// A cube half inside the volume, so the volume's rays must end on the cube's faces.
void addCubeIntoTheVolume(MainWindow& window) {
    core::Transform transform;
    transform.translation = {0.35f, 0.1f, 0.2f};
    transform.scale = glm::vec3(0.4f);
    window.document().addNode(core::NodeKind::Cube, "cube", transform);
}

// The share of pixels that differ from the view's background by more than a few steps.
double shareNotBackground(const core::Image& image) {
    const glm::vec3 background = ViewportWidget::kBackground;
    int drawn = 0;
    for (const glm::vec4& pixel : image.pixels) {
        const glm::vec3 d = glm::abs(glm::vec3(pixel) - background);
        drawn += std::max({d.r, d.g, d.b}) > 4.0f / 255.0f;
    }
    return double(drawn) / double(image.pixels.size());
}

TEST(CpuViews, DrawTheSamePictureAsTheOpenGlViews) {
    if (!probeOpenGl().usable) {
        GTEST_SKIP() << "no OpenGL 3.3 here to compare with";
    }
    std::unique_ptr<MainWindow> gl =
        test::showMainWindow({1200, 900}, MainWindow::ViewDrawing::OpenGl);
    std::unique_ptr<MainWindow> cpu =
        test::showMainWindow({1200, 900}, MainWindow::ViewDrawing::Cpu);
    for (MainWindow* window : {gl.get(), cpu.get()}) {
        openVolume(*window, "phantom:shepp-logan-modified:64");
        addCubeIntoTheVolume(*window);
    }
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        EXPECT_EQ(qobject_cast<CpuSurface*>(gl->viewport(i)->surface()), nullptr);
        EXPECT_NE(qobject_cast<CpuSurface*>(cpu->viewport(i)->surface()), nullptr);
        EXPECT_TRUE(cpu->viewport(i)->labelText().endsWith(" (CPU)"));
    }
    for (MainWindow* window : {gl.get(), cpu.get()}) {
        window->document().select(core::kNoNode);  // outlines are compared in the GL tests
    }
    for (const int i : {0, 2}) {  // perspective and front
        ViewportWidget* glView = gl->viewport(i);
        ViewportWidget* cpuView = cpu->viewport(i);
        // Past the interactive frames that opening starts: full frames from here on.
        for (ViewportWidget* view : {glView, cpuView}) {
            ASSERT_TRUE(QTest::qWaitFor([view] { return !view->isInteracting(); }, 60000));
        }
        ASSERT_EQ(glView->size(), cpuView->size());
        ASSERT_EQ(glView->camera().viewMatrix(), cpuView->camera().viewMatrix());
        const QImage glPicture = glView->grabFramebuffer();
        const QImage cpuPicture = cpuView->grabFramebuffer();
        savePicture(glPicture, i == 0 ? "views-gl-perspective.png" : "views-gl-front.png");
        savePicture(cpuPicture, i == 0 ? "views-cpu-perspective.png" : "views-cpu-front.png");
        const core::Image a = voxscope::test::imageOf(glPicture),
                          b = voxscope::test::imageOf(cpuPicture);
        ASSERT_EQ(a.width, b.width);
        EXPECT_GT(shareNotBackground(b), 0.05);  // the volume and the cube are there
        const double decibels = voxscope::test::psnr(a, b);
        std::printf("view %d (%dx%d): OpenGL against CPU %.1f dB PSNR\n", i, a.width, a.height,
                    decibels);
        EXPECT_GT(decibels, 45.0);  // measured: 53 and 57 dB
    }
    test::closeWithoutAsking(gl);
    test::closeWithoutAsking(cpu);
}

TEST(CpuViews, PickAndDropToAReducedResolutionWhileInteracting) {
    std::unique_ptr<MainWindow> window =
        test::showMainWindow({1200, 900}, MainWindow::ViewDrawing::Cpu);
    openVolume(*window, "phantom:marschner-lobb:32");
    const core::NodeId volume = window->document().volumeNode();
    ViewportWidget* view = window->viewport(0);
    window->document().select(core::kNoNode);
    QTest::mouseClick(view, Qt::LeftButton, {}, view->project({0, 0, 0}).toPoint());
    EXPECT_EQ(window->document().selected(), volume);
    view->setSmoothFrameMs(0.0);  // every full frame is too slow: the lowest resolution
    EXPECT_TRUE(QTest::qWaitFor([view] { return !view->isInteracting(); }, 20000));
    view->grabFramebuffer();
    EXPECT_EQ(view->lastFrameScale(), 1.0f);
    view->noteInteraction();
    const QImage reduced = view->grabFramebuffer();
    EXPECT_EQ(view->lastFrameScale(), ViewportWidget::kMinInteractiveScale);
    EXPECT_LT(reduced.width(), view->width());
    // The interaction pauses: the full frame comes by itself.
    EXPECT_TRUE(QTest::qWaitFor(
        [view] { return !view->isInteracting() && view->lastFrameScale() == 1.0f; }, 20000));
    test::closeWithoutAsking(window);
}

// A CPU frame is drawn off the GUI thread: a redraw only asks for it, and the picture arrives
// later, so the window answers meanwhile.
TEST(CpuViews, ARedrawAsksForAFrameThatArrivesLater) {
    std::unique_ptr<MainWindow> window =
        test::showMainWindow({1200, 900}, MainWindow::ViewDrawing::Cpu);
    openVolume(*window, "phantom:shepp-logan-modified:64");
    ViewportWidget* view = window->viewport(0);
    // The frames that opening asks for first (seconds each under AddressSanitizer).
    ASSERT_TRUE(QTest::qWaitFor([&] { return !view->framePending(); }, 120000));
    QSignalSpy frames(view, &ViewportWidget::frameTimed);
    view->redraw();
    EXPECT_TRUE(view->framePending());
    auto* surface = qobject_cast<CpuSurface*>(view->surface());
    ASSERT_NE(surface, nullptr);
    // The frame starts on its worker thread once the event loop runs on.
    ASSERT_TRUE(QTest::qWaitFor([&] { return surface->isDrawing(); }, 5000));
    EXPECT_TRUE(frames.isEmpty());
    ASSERT_TRUE(frames.wait(120000));
    std::printf("a %dx%d CPU frame of a 64^3 volume: %.0f ms\n", view->width(), view->height(),
                frames.front().front().toDouble());
    test::closeWithoutAsking(window);
}

// A picture of the window waits for the CPU views' frames, which are drawn on other threads:
// right after a change, each view in it shows the volume, not the empty frame before it.
TEST(CpuViews, AScreenshotWaitsForTheirFrames) {
    std::unique_ptr<MainWindow> window =
        test::showMainWindow({1200, 900}, MainWindow::ViewDrawing::Cpu);
    openVolume(*window, "phantom:shepp-logan-modified:64");
    window->document().select(core::kNoNode);
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        window->viewport(i)->redraw();
    }
    const auto path = std::filesystem::path(VOXSCOPE_TEST_OUTPUT_DIR) / "window-cpu-views.png";
    std::filesystem::create_directories(path.parent_path());
    ASSERT_TRUE(window->saveScreenshot(QString::fromStdString(path.string())));
    const QImage picture(QString::fromStdString(path.string()));
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        ViewportWidget* view = window->viewport(i);
        EXPECT_FALSE(view->framePending());
        const QRect area(view->mapTo(window.get(), QPoint(0, 0)), view->size());
        const qreal ratio = picture.devicePixelRatio();
        const QImage region = picture.copy(QRect(area.topLeft() * ratio, area.size() * ratio));
        EXPECT_GT(shareNotBackground(voxscope::test::imageOf(region)), 0.05) << "view " << i;
    }
    test::closeWithoutAsking(window);
}

// A transfer-function or render-settings edit changes every view's picture, so every view draws
// a new frame, with OpenGL and on the CPU alike.
TEST(Views, RedrawWhenTheTransferFunctionOrTheRenderSettingsChange) {
    for (const auto drawing : {MainWindow::ViewDrawing::OpenGl, MainWindow::ViewDrawing::Cpu}) {
        std::unique_ptr<MainWindow> window = test::showMainWindow({1200, 900}, drawing);
        openVolume(*window, "phantom:marschner-lobb:16");
        QTest::qWait(500);  // past the frames that opening draws
        const auto everyViewDraws = [&](const std::function<void()>& edit, const char* what) {
            std::vector<std::unique_ptr<QSignalSpy>> frames;
            for (int i = 0; i < MainWindow::kViewCount; ++i) {
                frames.push_back(
                    std::make_unique<QSignalSpy>(window->viewport(i), &ViewportWidget::frameTimed));
            }
            edit();
            for (int i = 0; i < MainWindow::kViewCount; ++i) {
                EXPECT_TRUE(QTest::qWaitFor([&] { return !frames[i]->isEmpty(); }, 10000))
                    << what << ": view " << i
                    << (drawing == MainWindow::ViewDrawing::Cpu ? " (CPU)" : " (OpenGL)");
            }
        };
        SceneDocument& document = window->document();
        everyViewDraws(
            [&] {
                core::TransferFunction function = document.transferFunction();
                function.setEntry(200, {1.0f, 0.0f, 0.0f, 1.0f});
                document.setTransferFunction(function, "edit");
            },
            "transfer function");
        everyViewDraws(
            [&] {
                core::RenderSettings settings = document.renderSettings();
                settings.mode = core::RenderMode::MaximumIntensityProjection;
                document.setRenderSettings(settings);
            },
            "render settings");
        test::closeWithoutAsking(window);
    }
}

// Run by ui.opengl_3_0 and ui.opengl_none (tests/CMakeLists.txt).
TEST(OpenGlMissing, TheViewsDrawOnTheCpuAndSayWhy) {
    const bool old = qEnvironmentVariableIsSet("MESA_GL_VERSION_OVERRIDE");
    const bool none = qgetenv("QT_XCB_GL_INTEGRATION") == "none";
    if (!old && !none) {
        GTEST_SKIP() << "run with MESA_GL_VERSION_OVERRIDE=3.0 or QT_XCB_GL_INTEGRATION=none";
    }
    const OpenGlSupport support = probeOpenGl();
    EXPECT_FALSE(support.usable);
    std::printf("OpenGL here: %s\n", qPrintable(support.reason));
    EXPECT_TRUE(support.reason.contains(none ? "found none" : "found 3.0"))
        << support.reason.toStdString();
    std::unique_ptr<MainWindow> window =
        test::showMainWindow({1200, 900}, MainWindow::ViewDrawing::OpenGl);
    openVolume(*window, "phantom:shepp-logan-modified:64");
    addCubeIntoTheVolume(*window);
    EXPECT_EQ(window->cpuReason(), support.reason);
    QTest::qWait(400);
    for (int i = 0; i < 4; ++i) {
        ViewportWidget* view = window->viewport(i);
        EXPECT_NE(qobject_cast<CpuSurface*>(view->surface()), nullptr);
        EXPECT_TRUE(view->labelText().endsWith(" (CPU)"));
        EXPECT_TRUE(view->drawError().isEmpty());
        EXPECT_GT(shareNotBackground(voxscope::test::imageOf(view->grabFramebuffer())), 0.05)
            << "view " << i;
    }
    const auto* note = window->statusBar()->findChild<QLabel*>("cpuViewsLabel");
    ASSERT_NE(note, nullptr);
    EXPECT_EQ(note->text(), "CPU views");
    EXPECT_TRUE(note->toolTip().contains(support.reason)) << note->toolTip().toStdString();
    // The whole window as a person sees it, through the same path as --screenshot.
    const auto folder = std::filesystem::path(VOXSCOPE_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(folder);
    const auto screenshot = folder / (none ? "window-without-opengl.png" : "window-opengl-3.0.png");
    EXPECT_TRUE(window->saveScreenshot(QString::fromStdString(screenshot.string())));
    test::closeWithoutAsking(window);
}

TEST(SoftwareOpenGl, IsKnownByItsRendererString) {
    EXPECT_TRUE(isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(isSoftwareRenderer("softpipe"));
    EXPECT_TRUE(isSoftwareRenderer("Software Rasterizer"));
    EXPECT_FALSE(isSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    EXPECT_FALSE(isSoftwareRenderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7)"));
    EXPECT_EQ(shortRendererName("llvmpipe (LLVM 15.0.6, 256 bits)"), "llvmpipe");
    EXPECT_EQ(shortRendererName("NVIDIA H100 80GB HBM3/PCIe/SSE2"), "NVIDIA H100 80GB HBM3");
}

// The status bar says which renderer draws the views: the OpenGL driver, and that it is
// software where it is (llvmpipe in CI), since frame times are then a CPU's.
TEST(CpuViews, TheStatusBarNamesTheOpenGlDriver) {
    const OpenGlSupport support = probeOpenGl();
    if (!support.usable) {
        GTEST_SKIP() << "no OpenGL 3.3 here: the views draw on the CPU, as the tests above show";
    }
    std::printf("OpenGL here: %s (software: %s)\n", qPrintable(support.renderer),
                support.software ? "yes" : "no");
    std::unique_ptr<MainWindow> window = test::showMainWindow({900, 700});
    EXPECT_EQ(qobject_cast<CpuSurface*>(window->viewport(0)->surface()), nullptr);
    const auto* note = window->statusBar()->findChild<QLabel*>("openGlLabel");
    ASSERT_NE(note, nullptr);
    EXPECT_TRUE(note->text().contains(support.renderer.section(' ', 0, 0)))
        << note->text().toStdString();
    EXPECT_EQ(note->toolTip(), support.renderer);
    EXPECT_EQ(note->text().contains("software"), support.software) << note->text().toStdString();
    test::closeWithoutAsking(window);
}

// The application's default: OpenGL on a GPU, the fast CPU caster over a software rasteriser
// (llvmpipe in CI), saying so in the status bar.
TEST(CpuViews, AutomaticDrawingTakesTheCpuCasterOverSoftwareOpenGl) {
    const OpenGlSupport support = probeOpenGl();
    if (!support.usable) {
        GTEST_SKIP() << "no OpenGL 3.3 here: the views draw on the CPU, as the tests above show";
    }
    std::unique_ptr<MainWindow> window =
        test::showMainWindow({900, 700}, MainWindow::ViewDrawing::Automatic);
    for (int i = 0; i < 4; ++i) {
        const bool cpu = qobject_cast<CpuSurface*>(window->viewport(i)->surface()) != nullptr;
        EXPECT_EQ(cpu, support.software)
            << "view " << i << " over " << qPrintable(support.renderer);
    }
    if (support.software) {
        EXPECT_TRUE(window->cpuReason().contains("software OpenGL"))
            << window->cpuReason().toStdString();
        EXPECT_TRUE(window->cpuReason().contains(shortRendererName(support.renderer)))
            << window->cpuReason().toStdString();
        const auto* note = window->statusBar()->findChild<QLabel*>("cpuViewsLabel");
        ASSERT_NE(note, nullptr);
        EXPECT_EQ(note->text(), "CPU views");
        EXPECT_TRUE(note->toolTip().contains(window->cpuReason())) << note->toolTip().toStdString();
    } else {
        EXPECT_TRUE(window->cpuReason().isEmpty()) << window->cpuReason().toStdString();
    }
    test::closeWithoutAsking(window);
}

}  // namespace
}  // namespace voxscope::ui
