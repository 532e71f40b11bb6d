// The volume node in the application: the transfer-function editor, the render settings, and
// a viewport's picture against `voxscope render`'s renderer.

#include <gtest/gtest.h>

#include <cmath>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <QWheelEvent>

#include "core/io/scene_io.h"
#include "core/transfer/auto_transfer.h"
#include "core/volume/phantom.h"
#include "grabbed_image.h"
#include "image_compare.h"
#include "main_window_fixture.h"
#include "orientation_scan.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/series_chooser.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/iso_value_slider.h"
#include "ui/panels/properties_panel.h"
#include "ui/panels/render_settings_panel.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/transfer_function_panel.h"
#include "ui/transfer/value_axis.h"
#include "ui/views/cut_overlay.h"
#include "ui/views/orientation_overlay.h"
#include "ui/views/slice_canvas.h"
#include "ui/views/viewport_widget.h"

namespace voxscope::ui {
namespace {

class VolumeUiTest : public test::MainWindowTest {
protected:
    void checkOnly(int channel) {
        for (int c = 0; c < 4; ++c) {
            panel()->channelBox(c)->setChecked(c == channel);
        }
    }
};

TEST_F(VolumeUiTest, TheLoaderMakesTheGradientsSoTheFirstShadedFrameDoesNotWaitForThem) {
    openVolume("phantom:marschner-lobb:32");
    const LoadedVolume& loaded = document().loadedVolume();
    ASSERT_TRUE(loaded.gradients);
    EXPECT_EQ(loaded.gradients->dims(), loaded.volume->dims());
}

TEST_F(VolumeUiTest, EditorIs256By256AndItsTallestBarIsExactlyItsHeight) {
    openVolume("phantom:marschner-lobb:32");
    // On the ramp the four curves cross any column at one point (the volume's own automatic
    // function has them at four heights there), so all but a few rows show the bar.
    document().setTransferFunction(core::TransferFunction(), "ramp");
    EXPECT_EQ(editor()->size(), QSize(256, 256));
    for (const bool logarithmic : {false, true}) {
        panel()->logarithmicBox()->setChecked(logarithmic);
        const auto& counts = document().loadedVolume().histogram.counts;
        const int tallest = int(std::max_element(counts.begin(), counts.end()) - counts.begin());
        EXPECT_EQ(editor()->barHeight(tallest), editor()->height());
        // And so it is drawn: the tallest bar's column is histogram grey up to the top row,
        // unless a curve passes there.
        const QImage picture = editor()->grab().toImage();
        int greyRows = 0;
        for (int row = 0; row < 256; ++row) {
            greyRows += picture.pixelColor(tallest, row) == QColor(200, 200, 205);
        }
        EXPECT_GT(greyRows, 240) << "bin " << tallest;
    }
}

TEST_F(VolumeUiTest, ADragWithOnlyRedCheckedChangesOnlyRedOverEveryEntryBetween) {
    openVolume("phantom:marschner-lobb:16");
    checkOnly(0);
    const core::TransferFunction before = document().transferFunction();
    // From entry 40 at value 1 (the top row) to entry 200 at value 0 (the bottom row).
    strokeEditor({40, 0}, {200, 255});
    const core::TransferFunction& after = document().transferFunction();
    for (int i = 0; i < 256; ++i) {
        for (int c = 1; c < 4; ++c) {
            ASSERT_EQ(after.entry(i)[c], before.entry(i)[c]) << "entry " << i << " channel " << c;
        }
        if (i < 40 || i > 200) {
            ASSERT_EQ(after.entry(i).r, before.entry(i).r) << "entry " << i;
        } else {
            ASSERT_NEAR(after.entry(i).r, 1.0f - float(i - 40) / 160.0f, 1e-5f) << "entry " << i;
        }
    }
    // The stroke is one undo step.
    document().undoStack().undo();
    EXPECT_TRUE(document().transferFunction() == before);
}

TEST_F(VolumeUiTest, SmoothAndResetChangeOnlyTheCheckedCurves) {
    openVolume("phantom:marschner-lobb:16");
    strokeEditor({100, 0}, {100, 0});  // a spike at entry 100 in all four curves
    const core::TransferFunction spiked = document().transferFunction();
    checkOnly(1);
    panel()->smooth();
    const core::TransferFunction smoothed = document().transferFunction();
    EXPECT_LT(smoothed.entry(100).g, 1.0f);
    EXPECT_GT(smoothed.entry(99).g, spiked.entry(99).g);
    for (const int c : {0, 2, 3}) {
        for (int i = 0; i < 256; ++i) {
            ASSERT_EQ(smoothed.entry(i)[c], spiked.entry(i)[c]);
        }
    }
    checkOnly(3);
    panel()->reset();
    for (int i = 0; i < 256; ++i) {
        ASSERT_EQ(document().transferFunction().entry(i).a, core::TransferFunction::rampEntry(i).a);
        ASSERT_EQ(document().transferFunction().entry(i).g, smoothed.entry(i).g);
    }
}

TEST_F(VolumeUiTest, SaveThenLoadRestoresTheCurvesExactly) {
    openVolume("phantom:marschner-lobb:16");
    strokeEditor({10, 30}, {250, 200});
    checkOnly(2);
    panel()->smooth();
    const core::TransferFunction saved = document().transferFunction();
    const QString path = QString::fromStdString(
        (std::filesystem::temp_directory_path() / "voxscope-ui-tf.json").string());
    ASSERT_TRUE(panel()->saveTo(path));
    panel()->reset();
    checkOnly(0);
    panel()->reset();
    ASSERT_FALSE(document().transferFunction() == saved);
    ASSERT_TRUE(panel()->loadFrom(path));
    EXPECT_TRUE(document().transferFunction() == saved);
    std::filesystem::remove(path.toStdString());
}

TEST_F(VolumeUiTest, TheVolumeNodeIsPickedMovedAndUndoneLikeAnyNode) {
    openVolume("phantom:shepp-logan-modified:32");
    // A click picks the volume where the picture shows it (kPickOpacity along the ray): on the
    // ramp the phantom's centre is that opaque from every side. Its automatic function keeps
    // the inside faint, and the side view's centre ray then stays under it.
    document().setTransferFunction(core::TransferFunction(), "ramp");
    const core::NodeId volume = document().volumeNode();
    ASSERT_NE(volume, core::kNoNode);
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        ViewportWidget* view = m_window->viewport(i);
        document().select(core::kNoNode);
        QTest::mouseClick(view, Qt::LeftButton, {}, view->project({0, 0, 0}).toPoint());
        EXPECT_EQ(document().selected(), volume) << "view " << i;
    }
    core::Transform moved = document().scene().node(volume).transform;
    moved.translation = {0.5f, 0.0f, 0.0f};
    document().setTransform(volume, moved);
    EXPECT_EQ(document().scene().node(volume).transform.translation.x, 0.5f);
    document().undoStack().undo();
    EXPECT_EQ(document().scene().node(volume).transform.translation.x, 0.0f);
}

// The mode box picks any of the five (the one control for the mode: no check box repeats one
// of its entries); one undo brings the previous mode back.
TEST_F(VolumeUiTest, TheModeBoxChoosesMinimumAndAverageProjections) {
    openVolume("phantom:marschner-lobb:16");
    RenderSettingsPanel* panel = m_window->renderSettingsPanel();
    QComboBox* mode = panel->modeBox();
    ASSERT_EQ(mode->count(), 5);
    mode->setCurrentIndex(int(core::RenderMode::MinimumIntensityProjection));
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::MinimumIntensityProjection);
    mode->setCurrentIndex(int(core::RenderMode::MaximumIntensityProjection));
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::MaximumIntensityProjection);
    mode->setCurrentIndex(int(core::RenderMode::AverageIntensityProjection));
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::AverageIntensityProjection);
    document().undoStack().undo();
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::MaximumIntensityProjection);
    EXPECT_EQ(mode->currentIndex(), int(core::RenderMode::MaximumIntensityProjection));
    for (const QCheckBox* check : panel->findChildren<QCheckBox*>()) {
        EXPECT_FALSE(check->text().contains("intensity", Qt::CaseInsensitive))
            << check->text().toStdString();
    }
}

// The iso value: greyed out until the isosurface is chosen, then set by its number (data
// units) or by a click and drag over the histogram, which is one undo step.
TEST_F(VolumeUiTest, TheIsoValueIsSetByItsNumberOrByDraggingOverTheHistogram) {
    openVolume("phantom:marschner-lobb:32");
    RenderSettingsPanel* panel = m_window->renderSettingsPanel();
    IsoValueSlider* slider = panel->isoSlider();
    QDoubleSpinBox* box = panel->isoBox();
    EXPECT_FALSE(slider->isEnabled());
    panel->modeBox()->setCurrentIndex(int(core::RenderMode::Isosurface));
    ASSERT_TRUE(slider->isEnabled());
    const core::ValueRange range = document().loadedVolume().volume->valueRange();
    // No value chosen yet: the middle of the volume's range shows.
    EXPECT_DOUBLE_EQ(box->value(), std::round(0.5 * (range.min + range.max)));
    EXPECT_FALSE(document().renderSettings().isoValue.has_value());
    box->selectAll();
    QTest::keyClicks(box, "40");
    QTest::keyClick(box, Qt::Key_Return);
    EXPECT_EQ(document().renderSettings().isoValue, 40.0f);
    const int undoSteps = document().undoStack().count();
    // Press at a quarter of the width, drag to three quarters: the value under the mouse.
    const int y = slider->height() / 2;
    QTest::mousePress(slider, Qt::LeftButton, {}, QPoint(slider->width() / 4, y));
    QMouseEvent move(QEvent::MouseMove, QPointF(3 * slider->width() / 4, y),
                     slider->mapToGlobal(QPointF(3 * slider->width() / 4, y)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(slider, &move);
    QTest::mouseRelease(slider, Qt::LeftButton, {}, QPoint(3 * slider->width() / 4, y));
    const double dragged = slider->valueAt(3 * slider->width() / 4);
    EXPECT_GT(dragged, slider->low() + 0.7 * (slider->high() - slider->low()));
    EXPECT_LT(dragged, slider->low() + 0.8 * (slider->high() - slider->low()));
    EXPECT_EQ(document().renderSettings().isoValue, float(dragged));
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);
    document().undoStack().undo();
    EXPECT_EQ(document().renderSettings().isoValue, 40.0f);
    EXPECT_DOUBLE_EQ(box->value(), 40.0);
}

// The Crop tool: each view shows the crop box with a handle on every face it can move; a drag
// moves the face with the mouse (the front view sees x across and y up, so the top face's
// handle moves y high) and is one undo step. The clip plane's handle moves its distance.
// A 2D view's selector shows a slice over its scene: the voxels through the default window, a
// wheel notch or Page Up one slice on, a drag to the right a wider window, and back to the
// scene. The phantom is a raw volume, so its k plane is the axial one.
TEST_F(VolumeUiTest, ATwoDimensionalViewShowsASliceThatTheWheelStepsThrough) {
    openVolume("phantom:shepp-logan-modified:32");
    ViewportWidget* top = viewOfKind(core::ViewKind::Top);
    ASSERT_NE(top, nullptr);
    SliceCanvas* canvas = top->sliceCanvas();
    ASSERT_NE(canvas, nullptr);
    EXPECT_FALSE(canvas->isVisible());
    top->sliceSelector()->setCurrentIndex(1 + int(core::SliceAxis::K));
    ASSERT_TRUE(canvas->isVisible());
    const core::Volume& volume = *document().loadedVolume().volume;
    const core::SlicePlane& plane = canvas->plane();
    EXPECT_EQ(plane.count, 32);
    EXPECT_EQ(plane.index, 15);  // the middle
    // Grey = value / max through the full range (key 0) [min, max] = [0, max].
    QTest::keyClick(canvas, Qt::Key_0);
    const QImage& image = canvas->image();
    ASSERT_EQ(image.width(), 32);
    const double max = volume.valueRange().max;
    for (const QPoint voxel : {QPoint(16, 16), QPoint(10, 20), QPoint(0, 0)}) {
        const double value = volume.at(voxel.x(), voxel.y(), 15);
        EXPECT_NEAR(qGray(image.pixel(voxel)), std::lround(255.0 * value / max), 1.0);
    }
    QWheelEvent wheel(QPointF(50, 50), canvas->mapToGlobal(QPointF(50, 50)), {}, {0, 120},
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(top, &wheel);  // the view under the canvas takes its input
    EXPECT_EQ(canvas->plane().index, 16);
    QTest::keyClick(canvas, Qt::Key_PageDown);
    QTest::keyClick(canvas, Qt::Key_PageDown);
    EXPECT_EQ(canvas->plane().index, 14);
    const double width = canvas->windowLevel().width;
    QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(10, 10));
    QMouseEvent drag(QEvent::MouseMove, QPointF(10 + canvas->width() / 2, 10),
                     canvas->mapToGlobal(QPointF(10 + canvas->width() / 2, 10)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &drag);
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(10 + canvas->width() / 2, 10));
    EXPECT_NEAR(canvas->windowLevel().width, 1.5 * width, 0.02 * width);  // half the range more
    EXPECT_TRUE(canvas->cornerText().startsWith("k 15 of 32"))
        << canvas->cornerText().toStdString();
    top->sliceSelector()->setCurrentIndex(0);
    EXPECT_FALSE(canvas->isVisible());
}

TEST_F(VolumeUiTest, TheCropToolDragsTheBoxFacesAndTheClipPlaneInTheViews) {
    openVolume("phantom:marschner-lobb:32");
    ViewportWidget* front = viewOfKind(core::ViewKind::Front);
    ASSERT_NE(front, nullptr);
    EXPECT_FALSE(front->cutOverlay().shape().has_value());  // not with the Select tool
    m_window->setTool(Tool::Crop);
    ASSERT_TRUE(front->cutOverlay().shape().has_value());
    const CutOverlay::Shape shape = *front->cutOverlay().shape();
    // Faces z low and z high point at the viewer: no handles. The others have one each.
    EXPECT_FALSE(shape.faces[4].has_value());
    EXPECT_FALSE(shape.faces[5].has_value());
    ASSERT_TRUE(shape.faces[3].has_value());
    ASSERT_TRUE(shape.faces[2].has_value());
    const QPointF top = *shape.faces[3];
    const double boxHeight = shape.faces[2]->y() - top.y();  // pixels for the whole y range
    ASSERT_GT(boxHeight, 50.0);
    const int undoSteps = document().undoStack().count();
    const QPoint press = top.toPoint();
    const QPoint release = press + QPoint(0, int(std::lround(boxHeight / 4)));
    QTest::mousePress(front, Qt::LeftButton, {}, press);
    for (int step = 1; step <= 4; ++step) {
        const QPointF at = press + QPointF(release - press) * (step / 4.0);
        QMouseEvent move(QEvent::MouseMove, at, front->mapToGlobal(at), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(front, &move);
    }
    QTest::mouseRelease(front, Qt::LeftButton, {}, release);
    const core::CropBox crop = document().renderSettings().crop;
    EXPECT_NEAR(crop.high.y, 0.75f, 0.02f);  // a quarter of the box down
    EXPECT_EQ(crop.low, glm::vec3(0.0f));
    EXPECT_EQ(crop.high.x, 1.0f);
    EXPECT_EQ(document().undoStack().count(), undoSteps + 1);   // the whole drag, one step
    EXPECT_EQ(document().selected(), document().volumeNode());  // the press selected nothing else
    document().undoStack().undo();
    EXPECT_EQ(document().renderSettings().crop, core::CropBox{});

    // The clip plane y >= 0 (local): its handle sits at the box's centre; dragging it up by a
    // quarter of the box's height moves the plane a quarter of the box's extent along y.
    core::RenderSettings settings = document().renderSettings();
    settings.clip = {true, {0.0f, 1.0f, 0.0f}, 0.0f};
    document().setRenderSettings(settings);
    ASSERT_TRUE(front->cutOverlay().shape()->clipAnchor.has_value());
    const QPoint anchor = front->cutOverlay().shape()->clipAnchor->toPoint();
    QTest::mousePress(front, Qt::LeftButton, {}, anchor);
    const QPointF up = anchor - QPointF(0, boxHeight / 4);
    QMouseEvent move(QEvent::MouseMove, up, front->mapToGlobal(up), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(front, &move);
    QTest::mouseRelease(front, Qt::LeftButton, {}, up.toPoint());
    const float extentY = document().loadedVolume().volume->normalizedExtent().y;
    EXPECT_NEAR(document().renderSettings().clip.distance, 0.25f * extentY, 0.02f * extentY);
}

TEST_F(VolumeUiTest, TheCropAndClipNumbersCutTheVolumeUndoably) {
    openVolume("phantom:marschner-lobb:16");
    RenderSettingsPanel* panel = m_window->renderSettingsPanel();
    // As a person types: a number, then Enter.
    const auto enter = [](QDoubleSpinBox* box, const QString& text) {
        box->selectAll();
        QTest::keyClicks(box, text);
        QTest::keyClick(box, Qt::Key_Return);
    };
    enter(panel->cropBox(1), "0.55");  // x high
    EXPECT_EQ(document().renderSettings().crop.high.x, 0.55f);
    enter(panel->cropBox(1), "0");  // behind x low: refused, the last cut stays
    EXPECT_EQ(document().renderSettings().crop.high.x, 0.55f);
    EXPECT_DOUBLE_EQ(panel->cropBox(1)->value(), 0.55);
    panel->clipBox()->click();
    enter(panel->clipDistanceBox(), "0.1");
    EXPECT_EQ(document().renderSettings().clip, (core::ClipPlane{true, {0.0f, 0.0f, 1.0f}, 0.1f}));
    panel->flipClip();
    EXPECT_EQ(document().renderSettings().clip,
              (core::ClipPlane{true, {0.0f, 0.0f, -1.0f}, -0.1f}));
    for (int step = 0; step < 4; ++step) {
        document().undoStack().undo();
    }
    EXPECT_EQ(document().renderSettings().crop, core::CropBox{});
    EXPECT_FALSE(document().renderSettings().clip.enabled);
    EXPECT_DOUBLE_EQ(panel->cropBox(1)->value(), 1.0);
}

// While the user interacts, slow frames drop to a lower resolution; a full frame follows as soon
// as the interaction pauses. Also prints the frame times (a record, not an assertion).
TEST_F(VolumeUiTest, InteractionDropsToReducedResolutionAndRecovers) {
    for (const char* file : {"lobster.raw", "cthead16.raw"}) {
        const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / file;
        if (!std::filesystem::exists(path)) {
            GTEST_SKIP() << "real data not found at " << path;
        }
        openVolume(QString::fromStdString(path.string()));
        ViewportWidget* view = m_window->viewport(0);
        view->setSmoothFrameMs(0.0);  // every full frame is too slow: the lowest resolution
        // Let the opening's own interactive frames settle (slow frames on a loaded machine can
        // take a while), then draw one full frame.
        EXPECT_TRUE(QTest::qWaitFor([view] { return !view->isInteracting(); }, 20000));
        // grabFramebuffer() draws a frame right now, whatever the event queue holds.
        view->grabFramebuffer();
        ASSERT_EQ(view->lastFrameScale(), 1.0f);
        const double full = view->fullFrameMs();
        view->noteInteraction();
        QElapsedTimer timer;
        timer.start();
        view->grabFramebuffer();
        const double reduced = double(timer.nsecsElapsed()) / 1e6;
        EXPECT_EQ(view->lastFrameScale(), ViewportWidget::kMinInteractiveScale);
        // The interaction pauses: the full frame comes by itself.
        EXPECT_TRUE(QTest::qWaitFor(
            [view] { return !view->isInteracting() && view->lastFrameScale() == 1.0f; }, 20000));
        std::printf("%s, %dx%d viewport: full frame %.1f ms, interactive (quarter size) %.1f ms\n",
                    file, view->width(), view->height(), full, reduced);
    }
}

// The viewport's own framebuffer against the `voxscope render` executable, run with the
// viewport's camera, transfer function (a volume opened alone starts with the automatic one:
// `--tf auto` on both sides), settings, size and background. Bound: 40 dB PSNR. Both
// run the same shaders on the same driver, so only 8-bit rounding should differ.
TEST_F(VolumeUiTest, AViewportShowsWhatVoxscopeRenderShows) {
    const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / "lobster.raw";
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "real data not found at " << path;
    }
    openVolume(QString::fromStdString(path.string()));
    ASSERT_EQ(document().transferFunction(),
              core::automaticTransferFunction(*document().loadedVolume().volume));
    ViewportWidget* perspective = m_window->viewport(0);
    document().select(core::kNoNode);  // no selection outline in the picture
    // Past the interactive frames that opening starts (a frame takes seconds under ASan).
    ASSERT_TRUE(QTest::qWaitFor([perspective] { return !perspective->isInteracting(); }, 60000));
    const core::Image viewport = voxscope::test::imageOf(perspective->grabFramebuffer());

    const core::OrbitCamera& camera = perspective->camera().orbit;
    ASSERT_EQ(camera.target, glm::vec3(0.0f));  // render always looks at the volume's centre
    const auto png = std::filesystem::temp_directory_path() / "voxscope-ui-render.png";
    QProcess render;
    render.start(VOXSCOPE_BINARY, {"render", QString::fromStdString(path.string()), "-o",
                                   QString::fromStdString(png.string()), "--size",
                                   QString("%1x%2").arg(viewport.width).arg(viewport.height),
                                   "--azimuth", QString::number(camera.azimuthDeg, 'g', 9),
                                   "--elevation", QString::number(camera.elevationDeg, 'g', 9),
                                   "--distance", QString::number(camera.distance, 'g', 9), "--fov",
                                   QString::number(camera.fovDeg, 'g', 9), "--background",
                                   "0.17,0.18,0.2", "--tf", "auto"});
    ASSERT_TRUE(render.waitForFinished(60000));
    ASSERT_EQ(render.exitCode(), 0) << render.readAllStandardError().toStdString();
    const core::Image expected = core::readPng(png);
    std::filesystem::remove(png);
    // Two empty pictures would agree too: the lobster must cover a good part of the view. The
    // automatic function clears the resin block around it (the ramp showed the block as a grey
    // box), so the lobster alone shows: about 3.5 % of the view at this distance.
    int lobsterPixels = 0;
    for (const glm::vec4& pixel : viewport.pixels) {
        lobsterPixels += glm::length(glm::vec3(pixel) - glm::vec3(0.17f, 0.18f, 0.20f)) > 0.05f;
    }
    EXPECT_GT(lobsterPixels, int(viewport.pixels.size() / 40));
    const double decibels = voxscope::test::psnr(viewport, expected);
    std::printf(
        "lobster covers %d pixels; viewport vs voxscope render: %.1f dB, largest difference "
        "%d/255\n",
        lobsterPixels, decibels, voxscope::test::maxByteDifference(viewport, expected));
    if (decibels < 40.0) {
        ADD_FAILURE() << "PSNR " << decibels << " dB; images in "
                      << voxscope::test::writeComparison("viewport-lobster", viewport, expected);
    }
}

TEST_F(VolumeUiTest, PatientVolumesShowTheirDirectionsAndTheSixStandardViews) {
    // The orientation scan in LAS (a mirrored storage): its node stands in section 5's axes.
    const test::ScratchDir dir;
    openVolume(QString::fromStdString(test::orientation::writeNifti(dir).string()));
    QTest::qWait(300);  // the views draw their first frames, and their overlays follow
    const auto letters = [&](int view) {
        const OrientationOverlay& overlay = m_window->viewport(view)->overlay();
        return QStringList{overlay.edgeLetters(0), overlay.edgeLetters(1), overlay.edgeLetters(2),
                           overlay.edgeLetters(3)};
    };
    EXPECT_EQ(letters(2), (QStringList{"R", "L", "S", "I"}));  // Front: the anterior view
    EXPECT_EQ(letters(1), (QStringList{"R", "L", "P", "A"}));  // Top: looking down from above
    EXPECT_EQ(letters(3), (QStringList{"A", "P", "S", "I"}));  // Side: from the patient's left
    EXPECT_EQ(letters(0), (QStringList{"", "", "", ""}));      // the 3D view has its marker

    // Its size in patient space and its values in data units, in the properties dock, and
    // the transfer function's axis over the values 50 to 250.
    PropertiesPanel* properties = m_window->properties();
    EXPECT_EQ(properties->volumeFact(0), "8x6x5 voxels");
    EXPECT_EQ(properties->volumeFact(1), "8 x 9 x 10 mm (spacing 1 x 1.5 x 2 mm)");
    EXPECT_EQ(properties->volumeFact(2), "50 to 250 (8-bit)");
    EXPECT_EQ(panel()->valueAxis()->ticks(), (std::vector<double>{50, 100, 150, 200, 250}));

    // Keys a user presses: P turns the 3D view to the posterior view wherever the pointer is;
    // with it over the 3D view, Ctrl+7 to the inferior.
    m_window->activateWindow();
    QTest::keyClick(m_window.get(), Qt::Key_P);
    EXPECT_EQ(m_window->viewport(0)->camera().orbit.azimuthDeg, 180.0f);
    ASSERT_TRUE(test::hover(m_window->viewport(0)));
    QTest::keyClick(m_window.get(), Qt::Key_7, Qt::ControlModifier);
    EXPECT_EQ(m_window->viewport(0)->camera().orbit.elevationDeg, -89.0f);
    EXPECT_EQ(m_window->viewport(0)->camera().orbit.azimuthDeg, 0.0f);
}

TEST_F(VolumeUiTest, RawVolumesHaveNoPatientLetters) {
    openVolume("phantom:marschner-lobb:16");
    QTest::qWait(300);
    EXPECT_EQ(m_window->viewport(2)->overlay().edgeLetters(0), "");
    EXPECT_EQ(m_window->properties()->volumeFact(1), "spacing 1 x 1 x 1");  // no unit
}

TEST_F(VolumeUiTest, AFolderOfTwoSeriesAsksWhichToOpenAndOpensThatOne) {
    // The orientation scan's sagittal series (8 images of 6 x 5) and a scout of 3 images of
    // 4 x 4 in the same folder.
    const test::ScratchDir dir;
    const std::filesystem::path folder = test::orientation::writeDicomSeries(dir);
    for (int i = 0; i < 3; ++i) {
        test::DicomImage scout;
        scout.seriesUid = "1.2.826.0.1.3680043.2.1125.2";
        scout.instanceUid = scout.seriesUid;
        scout.instanceUid.append(".").append(std::to_string(i + 1));
        scout.description = "scout";
        scout.position = {0.0, 0.0, 5.0 * i};
        scout.columns = scout.rows = 4;
        scout.pixels.assign(16, std::uint16_t(100 * (i + 1)));
        std::string name = "scout";
        test::writeDicomFile(folder / name.append(std::to_string(i)).append(".dcm"), scout);
    }
    // A person reads the list and picks the second row.
    QStringList rows;
    QTimer answer;
    QObject::connect(&answer, &QTimer::timeout, [&] {
        auto* chooser = qobject_cast<SeriesChooser*>(QApplication::activeModalWidget());
        if (!chooser) {
            return;
        }
        for (int row = 0; row < chooser->list()->topLevelItemCount(); ++row) {
            const QTreeWidgetItem* item = chooser->list()->topLevelItem(row);
            rows << QStringList{item->text(0), item->text(1), item->text(2), item->text(3)}.join(
                "|");
        }
        chooser->list()->setCurrentItem(chooser->list()->topLevelItem(1));
        chooser->accept();
    });
    answer.start(20);
    openVolume(QString::fromStdString(folder.string()));
    EXPECT_EQ(rows, (QStringList{"test series|CT|8|6 x 5", "scout|CT|3|4 x 4"}));
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(4, 4, 3));
    // The scene keeps the series chosen: reopened, it shows the scout again, unasked.
    answer.stop();
    const QString scene = QString::fromStdString(dir.file("two-series.scene.json").string());
    document().save(scene, {});
    EXPECT_EQ(core::readScene(scene.toStdString()).volume->series, "1.2.826.0.1.3680043.2.1125.2");
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    ASSERT_TRUE(m_window->openScene(scene));
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(4, 4, 3));
}

// A scene reopened over the volume it shows: its volume comes back. (It crashed in Mesa's
// glXSwapBuffers in 5 of 8 runs while the properties dock's volume rows came and went.)
TEST_F(VolumeUiTest, ASceneReopenedOverItsShownVolumeShowsItAgain) {
    openVolume("phantom:marschner-lobb:16");
    const test::ScratchDir dir;
    const QString scene = QString::fromStdString(dir.file("reopened.scene.json").string());
    document().save(scene, {});
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    ASSERT_TRUE(m_window->openScene(scene));
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_TRUE(document().loadedVolume().volume);
    EXPECT_EQ(document().loadedVolume().volume->dims(), glm::ivec3(16));
}

}  // namespace
}  // namespace voxscope::ui
