// The slice views in the application: the linked crosshair, the status bar's probe,
// window/level presets and their undo, the default planes of a medical volume, the slice state
// in the scene file and the ruler. Expected slices and values worked out by hand on the
// phantom (1 mm voxels) and on the orientation scan (1 x 1.5 x 2 mm, tests/common).

#include <gtest/gtest.h>

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>

#include "core/base/image.h"
#include "core/volume/value_domain.h"
#include "main_window_fixture.h"
#include "orientation_scan.h"
#include "shown_window.h"
#include "test_files.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/properties_panel.h"
#include "ui/shell/main_window.h"
#include "ui/views/interaction/slice_commands.h"
#include "ui/views/slice_canvas.h"
#include "ui/views/slice_planes_overlay.h"
#include "ui/views/viewport_widget.h"

namespace voxscope::ui {
namespace {

class SliceViewsTest : public test::MainWindowTest {
public:  // measureWheelSteps below drives the views through it
    const core::Volume& volume() { return *document().loadedVolume().volume; }
    SliceCanvas* show(core::ViewKind kind, core::SliceAxis axis) {
        ViewportWidget* view = viewOfKind(kind);
        view->sliceSelector()->setCurrentIndex(1 + int(axis));
        return view->sliceCanvas();
    }
    // The phantom's k, j and i planes in the top, front and side views.
    void showVoxelPlanes() {
        m_top = show(core::ViewKind::Top, core::SliceAxis::K);
        m_front = show(core::ViewKind::Front, core::SliceAxis::J);
        m_side = show(core::ViewKind::Side, core::SliceAxis::I);
    }
    // To the view a slice canvas fills, as the window system sends them: the canvas lets the
    // mouse through to its view, whose slice tools take it (and keep fractions of a pixel,
    // which an event passed on from the canvas would round away).
    static void sendMouse(QWidget* widget, QEvent::Type type, QPointF at, Qt::MouseButton button,
                          Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = {}) {
        QWidget* view = qobject_cast<SliceCanvas*>(widget) ? widget->parentWidget() : widget;
        QMouseEvent event(type, at, widget->mapToGlobal(at), button, buttons, modifiers);
        QApplication::sendEvent(view, &event);
    }
    static void drag(QWidget* widget, QPointF from, QPointF to, Qt::KeyboardModifiers modifiers) {
        sendMouse(widget, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton,
                  modifiers);
        for (int step = 1; step <= 4; ++step) {
            sendMouse(widget, QEvent::MouseMove, from + (to - from) * (step / 4.0), Qt::NoButton,
                      Qt::LeftButton, modifiers);
        }
        sendMouse(widget, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
    }

    SliceCanvas* m_top = nullptr;
    SliceCanvas* m_front = nullptr;
    SliceCanvas* m_side = nullptr;
};

TEST_F(SliceViewsTest, AClickMovesTheCrosshairAndTheOtherViewsStepToIt) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    ASSERT_EQ(m_top->plane().index, 15);  // the middle of 32
    ASSERT_EQ(m_front->plane().index, 15);
    // A click on the k plane's pixel (10, 20), voxel (10, 20, 15): the j view shows j = 20,
    // the i view i = 10, the k view stays.
    const QPoint at = m_top->widgetAt({10.0, 20.0}).toPoint();
    QTest::mouseClick(m_top, Qt::LeftButton, {}, at);
    ASSERT_TRUE(document().slices().crosshair.has_value());
    const glm::dvec3 voxel = core::voxelAtPatient(volume(), *document().slices().crosshair);
    EXPECT_NEAR(glm::distance(voxel, glm::dvec3(10, 20, 15)), 0.0, 0.5);
    EXPECT_EQ(m_front->plane().index, 20);
    EXPECT_EQ(m_side->plane().index, 10);
    EXPECT_EQ(m_top->plane().index, 15);
    const core::WindowLevel window = m_top->windowLevel();
    // Shift + drag on the j plane (i across, k down) to pixel (5, 7): voxel (5, 20, 7). The
    // window does not change (a Shift drag is the crosshair's).
    drag(m_front, m_front->widgetAt({25.0, 25.0}), m_front->widgetAt({5.0, 7.0}),
         Qt::ShiftModifier);
    EXPECT_EQ(m_top->plane().index, 7);
    EXPECT_EQ(m_side->plane().index, 5);
    EXPECT_EQ(m_front->plane().index, 20);
    EXPECT_EQ(m_top->windowLevel(), window);
    // The perspective view outlines the three planes, each in its colour.
    const SlicePlanesOverlay* planes = viewOfKind(core::ViewKind::Perspective)->slicePlanes();
    ASSERT_NE(planes, nullptr);
    ASSERT_EQ(planes->outlines().size(), 3u);
    EXPECT_EQ(planes->outlines()[0].colour, QColor(243, 74, 51));  // k stands for axial: red
}

TEST_F(SliceViewsTest, AShiftClickOnTheVolumeInThePerspectiveViewMovesTheSlicesThere) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    ViewportWidget* perspective = viewOfKind(core::ViewKind::Perspective);
    const QPointF centre(perspective->width() / 2.0, perspective->height() / 2.0);
    const core::Ray ray = perspective->rayAt(centre);
    QTest::mouseClick(perspective, Qt::LeftButton, Qt::ShiftModifier, centre.toPoint());
    ASSERT_TRUE(document().slices().crosshair.has_value());
    const glm::dvec3 crosshair = *document().slices().crosshair;
    // On the clicked ray, where it first sees the head: in front of the volume's centre.
    const glm::dvec3 voxel = core::voxelAtPatient(volume(), crosshair);
    const glm::vec3 world(core::localAtVoxel(volume(), voxel));  // the node is the identity
    const glm::vec3 offset = world - ray.origin;
    EXPECT_NEAR(glm::length(offset - glm::dot(offset, ray.direction) * ray.direction), 0.0, 1e-3);
    EXPECT_LT(glm::dot(offset, ray.direction), glm::dot(-ray.origin, ray.direction));
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(voxel, glm::dvec3(-0.5))) &&
                glm::all(glm::lessThanEqual(voxel, glm::dvec3(31.5))));
    EXPECT_EQ(m_top->plane().index, int(std::lround(voxel.z)));
    EXPECT_EQ(m_front->plane().index, int(std::lround(voxel.y)));
    EXPECT_EQ(m_side->plane().index, int(std::lround(voxel.x)));
}

TEST_F(SliceViewsTest, TheStatusBarGivesTheVoxelUnderTheCursor) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    const QPointF at = m_top->widgetAt({10.0, 20.0});
    sendMouse(m_top, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);
    const QString message = m_window->statusBar()->currentMessage();
    const int value = volume().at(10, 20, 15);  // identity units
    EXPECT_EQ(message, QString("value %1  voxel (10, 20, 15)  at (10.0, 20.0, 15.0) mm")
                           .arg(QString::number(double(value), value >= 100 ? 'f' : 'g',
                                                value >= 100 ? 0 : 3)))
        << message.toStdString();
    EXPECT_EQ(m_top->probeText(QPointF(-5, -5)), QString());  // outside the slice
}

// The pointer passing over a slice, with no button down, only probes: the crosshair, the
// window and the undo history stay as they were, whatever modifier is held.
TEST_F(SliceViewsTest, HoveringOverASliceMovesNothing) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    const auto crosshair = document().slices().crosshair;
    const core::WindowLevel window = m_top->windowLevel();
    const int steps = document().undoStack().count();
    const int frontIndex = m_front->plane().index;
    for (const Qt::KeyboardModifiers modifiers :
         {Qt::KeyboardModifiers(), Qt::KeyboardModifiers(Qt::ShiftModifier),
          Qt::KeyboardModifiers(Qt::ControlModifier)}) {
        for (const glm::dvec2 at : {glm::dvec2(5.0, 7.0), glm::dvec2(20.0, 25.0)}) {
            sendMouse(m_top, QEvent::MouseMove, m_top->widgetAt(at), Qt::NoButton, Qt::NoButton,
                      modifiers);
        }
    }
    EXPECT_EQ(document().slices().crosshair, crosshair);
    EXPECT_EQ(m_front->plane().index, frontIndex);
    EXPECT_EQ(m_top->windowLevel(), window);
    EXPECT_EQ(document().undoStack().count(), steps);
}

TEST_F(SliceViewsTest, PresetsAndDragsSetTheWindowOneUndoStepEach) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    // The automatic window: the phantom's histogram without its extreme half percents.
    const core::WindowLevel automatic = m_top->windowLevel();
    EXPECT_EQ(automatic, core::robustWindowLevel(volume(), document().loadedVolume().histogram));
    const int steps = document().undoStack().count();
    ASSERT_TRUE(test::hover(m_top));
    QTest::keyClick(m_top, Qt::Key_1);
    EXPECT_EQ(m_front->windowLevel(), (core::WindowLevel{80.0, 40.0}));  // one window for all
    QTest::keyClick(m_top, Qt::Key_3);
    EXPECT_EQ(m_top->windowLevel(), (core::WindowLevel{1500.0, -600.0}));
    // A drag of half the width to the right: wider by half the volume's range, one step
    // however many moves.
    const double range = core::defaultWindowLevel(volume()).width;
    drag(m_top, QPointF(10, 10), QPointF(10 + m_top->width() / 2.0, 10), {});
    EXPECT_NEAR(m_top->windowLevel().width, 1500.0 + 0.5 * range, 0.02 * range);
    EXPECT_EQ(document().undoStack().count(), steps + 3);
    document().undoStack().undo();
    EXPECT_EQ(m_top->windowLevel(), (core::WindowLevel{1500.0, -600.0}));
    document().undoStack().undo();
    document().undoStack().undo();
    EXPECT_EQ(m_top->windowLevel(), automatic);
    QTest::keyClick(m_top, Qt::Key_0);
    EXPECT_EQ(m_top->windowLevel(), core::defaultWindowLevel(volume()));
    // Over the perspective view 1 looks from the front (azimuth 0), and the slices' window
    // stays.
    ViewportWidget* perspective = viewOfKind(core::ViewKind::Perspective);
    core::ViewCamera camera = perspective->camera();
    camera.orbit.azimuthDeg = 40.0f;
    perspective->setCamera(camera);
    ASSERT_TRUE(test::hover(perspective));
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_1);
    EXPECT_EQ(perspective->camera().orbit.azimuthDeg, 0.0f);
    EXPECT_EQ(m_top->windowLevel(), core::defaultWindowLevel(volume()));
}

// A key goes to the view under the pointer, whoever has the keyboard focus: over a slice view
// that nobody clicked, 2 and 3 are its bone and lung windows, neither a letter typed into the
// properties dock's name field that has the focus nor the perspective camera's Look from.
TEST_F(SliceViewsTest, AKeyOverAnUnclickedSliceViewSetsItsWindowWhereverTheFocusIs) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    QLineEdit* name = nullptr;
    for (QLineEdit* edit : m_window->properties()->findChildren<QLineEdit*>()) {
        if (!qobject_cast<QAbstractSpinBox*>(edit->parentWidget()) && edit->isEnabled()) {
            name = edit;
            break;
        }
    }
    ASSERT_NE(name, nullptr);
    name->setFocus();
    ASSERT_EQ(QApplication::focusWidget(), name);
    const QString text = name->text();
    ViewportWidget* perspective = viewOfKind(core::ViewKind::Perspective);
    core::ViewCamera camera = perspective->camera();
    camera.orbit.azimuthDeg = 40.0f;
    perspective->setCamera(camera);
    ASSERT_TRUE(test::hover(m_top));
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_2);
    EXPECT_EQ(m_top->windowLevel(), (core::WindowLevel{2000.0, 500.0}));
    EXPECT_EQ(name->text(), text);
    // The perspective view with the focus (as the window starts): 3 is still the slice's.
    perspective->setFocus();
    ASSERT_EQ(QApplication::focusWidget(), perspective);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_3);
    EXPECT_EQ(m_top->windowLevel(), (core::WindowLevel{1500.0, -600.0}));
    EXPECT_EQ(perspective->camera().orbit.azimuthDeg, camera.orbit.azimuthDeg);
    EXPECT_EQ(perspective->camera().orbit.elevationDeg, camera.orbit.elevationDeg);
    // A key the slice view does not take goes its usual way: A is View > Look from's anterior.
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_A);
    EXPECT_EQ(perspective->camera().orbit.azimuthDeg, 0.0f);
}

TEST_F(SliceViewsTest, ThroughTheTransferFunctionAPixelHasItsValuesColour) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    const int steps = document().undoStack().count();
    slice_commands::setThroughTransferFunction(document(), true);
    EXPECT_EQ(document().undoStack().count(), steps + 1);
    const core::ValueDomain domain = core::defaultValueDomain(volume());
    for (const QPoint voxel : {QPoint(16, 16), QPoint(10, 20), QPoint(0, 0)}) {
        const glm::vec4 colour = document().transferFunction().classify(
            float(volume().at(voxel.x(), voxel.y(), 15)), domain);
        const QRgb pixel = m_top->image().pixel(voxel);
        EXPECT_EQ(qRed(pixel), core::toByte(colour.r));
        EXPECT_EQ(qGreen(pixel), core::toByte(colour.g));
        EXPECT_EQ(qBlue(pixel), core::toByte(colour.b));
    }
    EXPECT_TRUE(m_top->cornerText().endsWith("\nthrough the transfer function"))
        << m_top->cornerText().toStdString();
    document().undoStack().undo();
    EXPECT_FALSE(document().slices().display.throughTransferFunction);
    const QRgb grey = m_top->image().pixel(16, 16);
    EXPECT_EQ(qRed(grey), qGreen(grey));
}

TEST_F(SliceViewsTest, AMedicalVolumeOpensInAxialCoronalAndSagittalARawOneInTheScene) {
    test::ScratchDir dir;
    openVolume(QString::fromStdString(test::orientation::writeNrrd(dir).string()));
    EXPECT_EQ(viewOfKind(core::ViewKind::Top)->sliceCanvas()->axis(), core::SliceAxis::Axial);
    EXPECT_EQ(viewOfKind(core::ViewKind::Front)->sliceCanvas()->axis(), core::SliceAxis::Coronal);
    EXPECT_EQ(viewOfKind(core::ViewKind::Side)->sliceCanvas()->axis(), core::SliceAxis::Sagittal);
    EXPECT_EQ(viewOfKind(core::ViewKind::Side)->sliceSelector()->currentText(), "Sagittal");
    // The marked corner (Right, Anterior, Superior) is top left of the coronal slice through
    // it; its 250 shows white through the automatic window [50, 250] (8 voxels of 240 at 250
    // are more than the top half percent).
    SliceCanvas* coronal = viewOfKind(core::ViewKind::Front)->sliceCanvas();
    document().setCrosshair(test::orientation::kOrigin);  // voxel (0, 0, 0): R, A, I corner
    EXPECT_EQ(coronal->plane().index, 0);
    EXPECT_EQ(qGray(coronal->image().pixel(0, 0)), 255);
    openVolume("phantom:shepp-logan-modified:32");
    for (const core::ViewKind kind :
         {core::ViewKind::Top, core::ViewKind::Front, core::ViewKind::Side}) {
        EXPECT_FALSE(viewOfKind(kind)->sliceCanvas()->isVisible());
        EXPECT_EQ(viewOfKind(kind)->sliceSelector()->currentIndex(), 0);
    }
}

TEST_F(SliceViewsTest, TheSceneFileKeepsTheSliceViews) {
    openVolume("phantom:shepp-logan-modified:32");
    showVoxelPlanes();
    QTest::mouseClick(m_top, Qt::LeftButton, {}, m_top->widgetAt({10.0, 20.0}).toPoint());
    m_top->setFocus();
    QTest::keyClick(m_top, Qt::Key_4);
    viewOfKind(core::ViewKind::Side)->sliceSelector()->setCurrentIndex(0);  // the scene
    const core::SliceState saved = document().slices();
    test::ScratchDir dir;
    const QString path = QString::fromStdString(dir.file("slices.json").string());
    document().save(path, {});
    document().clear();
    EXPECT_FALSE(m_top->isVisible());
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    ASSERT_TRUE(m_window->openScene(path));
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_TRUE(document().slices() == saved);
    EXPECT_EQ(m_top->plane().index, 15);
    EXPECT_EQ(m_front->plane().index, 20);
    EXPECT_EQ(m_top->windowLevel(), (core::WindowLevel{400.0, 40.0}));
    EXPECT_TRUE(m_top->isVisible());
    EXPECT_FALSE(m_side->isVisible());
    EXPECT_EQ(viewOfKind(core::ViewKind::Front)->sliceSelector()->currentText(), "j plane");
}

TEST_F(SliceViewsTest, TheRulerMeasuresInMillimetres) {
    test::ScratchDir dir;
    openVolume(QString::fromStdString(test::orientation::writeNrrd(dir).string()));
    // The j plane: i across at 1 mm, k down at 2 mm. Pixel (0, 0) to (3, 2): 3 by 4 mm, 5 mm.
    SliceCanvas* canvas = show(core::ViewKind::Front, core::SliceAxis::J);
    drag(canvas, canvas->widgetAt({0.0, 0.0}), canvas->widgetAt({3.0, 2.0}), Qt::ControlModifier);
    ASSERT_TRUE(canvas->rulerMm().has_value());
    EXPECT_NEAR(*canvas->rulerMm(), 5.0, 1e-6);
    EXPECT_TRUE(document().transferPeaks().empty());  // a drag measures, it adds no peak
    canvas->setFocus();
    QTest::keyClick(canvas, Qt::Key_Escape);
    EXPECT_FALSE(canvas->rulerMm().has_value());
}

TEST_F(SliceViewsTest, ACtrlClickAddsAPeakAtTheValueUnderTheCursor) {
    // 8-bit, 100 everywhere: whatever pixel the click lands on, the value is 100.
    test::ScratchDir dir;
    const std::string bytes = "6 5 4\n1 1 1\n" + std::string(6 * 5 * 4, char(100));
    openVolume(QString::fromStdString(dir.write("hundred.raw", bytes).string()));
    SliceCanvas* canvas = show(core::ViewKind::Top, core::SliceAxis::K);
    const int undoSteps = document().undoStack().count();
    const QPointF at = canvas->widgetAt({2.0, 3.0});
    // Press and release in place, the mouse trembling by one pixel.
    drag(canvas, at, at + QPointF(1, 0), Qt::ControlModifier);
    ASSERT_EQ(document().transferPeaks().size(), 1u);
    EXPECT_EQ(document().transferPeaks()[0].centre, 100.0);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);
    EXPECT_FALSE(canvas->rulerMm().has_value());  // no ruler of length 0 left behind
    // The 3D view's next frame shows it, timed from the click.
    ViewportWidget* perspective = viewOfKind(core::ViewKind::Perspective);
    QTRY_VERIFY_WITH_TIMEOUT(perspective->lastPeakMs().has_value(), 20000);
    EXPECT_GT(*perspective->lastPeakMs(), 0.0);
    document().undoStack().undo();
    EXPECT_TRUE(document().transferPeaks().empty());
}

// A measurement, not a check (run with --gtest_also_run_disabled_tests): one wheel step of a
// slice view on pancreas16 (512 x 512 x 134), the resampling and the repaint, in each plane,
// with the views drawn by OpenGL and on the CPU.
void measureWheelSteps(SliceViewsTest& test, const char* drawnBy) {
    for (const core::SliceAxis axis :
         {core::SliceAxis::Axial, core::SliceAxis::Coronal, core::SliceAxis::Sagittal}) {
        SliceCanvas* canvas = test.show(core::ViewKind::Top, axis);
        constexpr int kSteps = 20;
        double resampleMs = 0.0;
        QElapsedTimer timer;
        timer.start();
        for (int step = 0; step < kSteps; ++step) {
            QWheelEvent wheel(QPointF(50, 50), canvas->mapToGlobal(QPointF(50, 50)), {},
                              {0, step < kSteps / 2 ? 120 : -120}, Qt::NoButton, Qt::NoModifier,
                              Qt::NoScrollPhase, false);
            QApplication::sendEvent(canvas->parentWidget(), &wheel);  // its view takes it
            resampleMs += canvas->lastSliceMs();
            canvas->repaint();  // drawn now, not at the next event loop
        }
        const double totalMs = double(timer.nsecsElapsed()) / 1e6;
        std::printf("%s views, %s %dx%d: step %.1f ms (resampling %.1f ms, repaint at %dx%d)\n",
                    drawnBy, core::sliceAxisName(axis), canvas->plane().width,
                    canvas->plane().height, totalMs / kSteps, resampleMs / kSteps, canvas->width(),
                    canvas->height());
    }
}

TEST_F(SliceViewsTest, DISABLED_MeasureAWheelStepOnPancreas16) {
    const std::filesystem::path path = test::realDataFile("pancreas16.raw");
    VOXSCOPE_REQUIRE_DATA(path);
    openVolume(QString::fromStdString(path.string()));
    measureWheelSteps(*this, "OpenGL");
    test::closeWithoutAsking(m_window);
    m_window = test::showMainWindow({1400, 1000}, MainWindow::ViewDrawing::Cpu);
    openVolume(QString::fromStdString(path.string()));
    measureWheelSteps(*this, "CPU");
}

}  // namespace
}  // namespace voxscope::ui
