// The real main window, driven with mouse events as a person would.
#include "ui/shell/main_window.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include "core/io/scene_io.h"
#include "core/scene/primitive_shape.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/panels/outliner_panel.h"

namespace voxscope::ui {
namespace {

// Messages Qt printed while a test ran: a warning is a failure.
QStringList g_messages;
void recordMessage(QtMsgType type, const QMessageLogContext&, const QString& text) {
    if (type != QtDebugMsg && type != QtInfoMsg) {
        g_messages << text;
    }
}

class MainWindowTest : public testing::Test {
protected:
    void SetUp() override {
        g_messages.clear();
        m_previousHandler = qInstallMessageHandler(recordMessage);
        m_window = test::showMainWindow();
    }
    void TearDown() override {
        test::closeWithoutAsking(m_window);
        qInstallMessageHandler(m_previousHandler);
        EXPECT_TRUE(g_messages.isEmpty()) << g_messages.join("\n").toStdString();
    }

    SceneDocument& document() { return m_window->document(); }
    ViewportWidget* view(int i) { return m_window->viewport(i); }

    // A press, moves in steps and a release, each event carrying the held button as a real
    // mouse's would.
    static void drag(QWidget* widget, QPointF from, QPointF to) {
        QMouseEvent press(QEvent::MouseButtonPress, from, widget->mapToGlobal(from), Qt::LeftButton,
                          Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(widget, &press);
        constexpr int kSteps = 8;
        for (int step = 1; step <= kSteps; ++step) {
            const QPointF at = from + (to - from) * (double(step) / kSteps);
            QMouseEvent move(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(widget, &move);
        }
        QMouseEvent release(QEvent::MouseButtonRelease, to, widget->mapToGlobal(to), Qt::LeftButton,
                            Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(widget, &release);
    }

    std::unique_ptr<MainWindow> m_window;
    QtMessageHandler m_previousHandler = nullptr;
};

glm::vec3 worldPosition(const core::Scene& scene, core::NodeId id) {
    return glm::vec3(scene.worldMatrix(id) * glm::vec4(0, 0, 0, 1));
}

TEST_F(MainWindowTest, ClickOnAPrimitivesProjectedCentreSelectsItInEachView) {
    core::Transform placed;
    placed.translation = {0.4f, 0.3f, -0.2f};
    const core::NodeId sphere = document().addNode(core::NodeKind::Sphere, "ball", placed);
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        document().select(core::kNoNode);
        const QPointF centre = view(i)->project(placed.translation);
        QTest::mouseClick(view(i), Qt::LeftButton, {}, centre.toPoint());
        EXPECT_EQ(document().selected(), sphere) << "view " << i;
        // A click on empty space clears the selection.
        QTest::mouseClick(view(i), Qt::LeftButton, {}, QPoint(3, 3));
        EXPECT_EQ(document().selected(), core::kNoNode) << "view " << i;
    }
}

TEST_F(MainWindowTest, TranslateDragMovesByTheWorldDistanceUnderTheMouseAndUndoRestores) {
    const core::NodeId cube = document().addNode(core::NodeKind::Cube, "cube");
    m_window->setTool(Tool::Translate);
    ViewportWidget* front = view(2);
    // The front view is orthographic: its height in pixels shows orthoHeight world units.
    const double worldPerPixel = front->camera().orbit.orthoHeight / front->height();
    const QPointF from = front->project({0, 0, 0});
    drag(front, from, from + QPointF(60, -30));
    const glm::vec3 moved = worldPosition(document().scene(), cube);
    EXPECT_NEAR(moved.x, 60 * worldPerPixel, 1e-3);
    EXPECT_NEAR(moved.y, 30 * worldPerPixel, 1e-3);  // up the screen is +y
    EXPECT_NEAR(moved.z, 0.0, 1e-5);                 // the front view cannot move it in depth
    // One drag is one undo step.
    document().undoStack().undo();
    EXPECT_EQ(worldPosition(document().scene(), cube), glm::vec3(0.0f));
    document().undoStack().redo();
    EXPECT_NEAR(worldPosition(document().scene(), cube).x, 60 * worldPerPixel, 1e-3);
}

TEST_F(MainWindowTest, TranslateInThePerspectiveViewFollowsTheMouse) {
    const core::NodeId cone = document().addNode(core::NodeKind::Cone, "cone");
    m_window->setTool(Tool::Translate);
    ViewportWidget* perspective = view(0);
    const QPointF from = perspective->project({0, 0, 0});
    drag(perspective, from, from + QPointF(40, 25));
    // The node's origin is now under the mouse again.
    const QPointF landed = perspective->project(worldPosition(document().scene(), cone));
    EXPECT_NEAR(landed.x(), from.x() + 40, 0.5);
    EXPECT_NEAR(landed.y(), from.y() + 25, 0.5);
}

TEST_F(MainWindowTest, RotateDragTurnsWithTheArcball) {
    const core::NodeId torus = document().addNode(core::NodeKind::Torus, "torus");
    m_window->setTool(Tool::Rotate);
    ViewportWidget* front = view(2);
    const QPointF centre = front->project({0, 0, 0});
    // Press on the torus's tube right of its centre and drag further right: on the arcball
    // (radius 0.45 of the view's smaller side, about the node's centre) both points lie on the
    // great circle through the view's x axis, so the turn is about the vertical axis by the
    // difference of their angles, asin(b) - asin(a).
    const double radius = 0.45 * std::min(front->width(), front->height());
    const QPointF press = front->project({core::kTorusMajorRadius, 0, 0});
    const QPointF release = press + QPointF(40, 0);
    drag(front, press, release);
    const glm::quat turned = document().scene().node(torus).transform.rotation;
    const double a = (press.x() - centre.x()) / radius, b = (release.x() - centre.x()) / radius;
    const double expected = glm::degrees(std::asin(b) - std::asin(a));
    ASSERT_NEAR(glm::degrees(glm::angle(turned)), expected, 0.5);
    EXPECT_NEAR(std::abs(glm::axis(turned).y), 1.0, 1e-3);
    document().undoStack().undo();
    EXPECT_EQ(document().scene().node(torus).transform.rotation, glm::quat(1, 0, 0, 0));
}

TEST_F(MainWindowTest, OutlinerFollowsTheSceneAndTheSelection) {
    const core::NodeId a = document().addNode(core::NodeKind::Cube, "a");
    const core::NodeId b = document().addNode(core::NodeKind::Sphere, "b");
    ASSERT_NE(m_window->outliner()->itemFor(a), nullptr);
    EXPECT_TRUE(m_window->outliner()->itemFor(b)->isSelected());  // a new node is selected
    document().rename(a, "renamed");
    EXPECT_EQ(m_window->outliner()->itemFor(a)->text(0), "renamed");
    ASSERT_TRUE(document().reparent(b, a, -1));
    EXPECT_EQ(m_window->outliner()->itemFor(b)->parent(), m_window->outliner()->itemFor(a));
    m_window->outliner()->setCurrentItem(m_window->outliner()->itemFor(a));
    EXPECT_EQ(document().selected(), a);
    document().removeNode(a);  // takes b with it
    EXPECT_EQ(m_window->outliner()->topLevelItemCount(), 0);
    document().undoStack().undo();
    EXPECT_EQ(m_window->outliner()->topLevelItemCount(), 1);
    EXPECT_TRUE(document().scene().contains(b));
}

TEST_F(MainWindowTest, LoadsAScenePaintsAndQuitsWithoutWarnings) {
    const auto path = std::filesystem::temp_directory_path() / "voxscope-ui-test-scene.json";
    core::SceneFileContents saved;
    saved.scene.add(core::NodeKind::Cylinder, "cylinder");
    saved.scene.add(core::NodeKind::Plane, "floor");
    core::writeScene(path, saved);
    ASSERT_TRUE(m_window->openScene(QString::fromStdString(path.string())));
    EXPECT_EQ(document().scene().size(), 2u);
    for (int i = 0; i < MainWindow::kViewCount; ++i) {
        view(i)->repaint();
    }
    QTest::qWait(50);
    std::filesystem::remove(path);
    // A picture for people to look at (not compared): the window with the cylinder selected.
    document().select(document().scene().topLevel().front());
    const auto folder = std::filesystem::path(VOXSCOPE_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(folder);
    EXPECT_TRUE(
        m_window->saveScreenshot(QString::fromStdString((folder / "main-window.png").string())));
    // TearDown closes the window and checks that Qt printed nothing.
}

}  // namespace
}  // namespace voxscope::ui
