#pragma once

// libepoxy must come before any Qt OpenGL header, which would otherwise pull in the system's
// GL/gl.h and clash with epoxy's own declarations (render's headers include epoxy).
#include <epoxy/gl.h>

#include <QOpenGLWidget>
#include <QPoint>
#include <QTimer>
#include <memory>
#include <optional>

#include "core/camera.h"
#include "core/scene.h"
#include "core/view_camera.h"

class QLabel;

namespace voxscope::render {
class SceneFrame;
class SceneRenderer;
class VolumeRenderer;
}  // namespace voxscope::render

namespace voxscope::ui {

class GpuShare;
class SceneDocument;

/// What a left drag on a node does.
enum class Tool { Select, Translate, Rotate };

/// One view of the scene. Left click picks; a left drag moves (Translate) or turns (Rotate)
/// the selected node; right drag orbits (perspective) or pans (orthographic); middle drag or
/// Shift + right drag pans; the wheel zooms.
class ViewportWidget : public QOpenGLWidget {
    Q_OBJECT

public:
    ViewportWidget(SceneDocument& document, GpuShare& gpuShare, core::ViewKind kind,
                   QWidget* parent = nullptr);
    ~ViewportWidget() override;

    core::ViewCamera& camera() { return m_camera; }
    const core::ViewCamera& camera() const { return m_camera; }
    void setCamera(const core::ViewCamera& camera);
    void setTool(Tool tool) { m_tool = tool; }

    /// The world ray under a point of the widget (logical pixels from its top-left corner).
    core::Ray rayAt(QPointF point) const;
    /// Where a world point appears in the widget, in logical pixels.
    QPointF project(glm::vec3 world) const;

    /// Called on every step of an interaction (a drag, the wheel, a transfer-function stroke):
    /// frames then render at reduced resolution when full ones are slow, and one full frame
    /// follows as soon as the interaction pauses.
    void noteInteraction();
    bool isInteracting() const { return m_interacting; }
    /// The fraction of the resolution (per side) the last frame was drawn at.
    float lastFrameScale() const { return m_lastScale; }
    static constexpr float kMinInteractiveScale = 0.25f;
    /// The frame time (ms) interactive frames aim at: slower full frames drop to the
    /// resolution that should meet it, down to a quarter per side.
    void setSmoothFrameMs(double milliseconds) { m_smoothFrameMs = milliseconds; }
    /// Why this view cannot draw (no OpenGL 3.3, shaders that do not compile), or empty.
    QString drawError() const { return m_drawError; }
    /// The text in the view's corner: its title, or what went wrong.
    QString labelText() const;
    /// The last full-resolution frame's time in milliseconds.
    double fullFrameMs() const { return m_fullFrameMs; }

signals:
    /// Milliseconds the last frame took, GPU work included.
    void frameTimed(double milliseconds);
    void cameraChanged();

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    struct NodeDrag {
        core::NodeId node;
        core::Transform start;  // the node's local transform at the press
        glm::mat4 parentWorld;  // worldFromParent
        glm::vec3 pivotWorld;   // the node's origin in the world
        glm::vec3 grabWorld;    // where the press ray met the drag plane
        QPointF pressPosition;
        int mergeKey;
    };
    glm::mat4 worldFromClip() const;
    float aspect() const;
    void releaseGl();
    void beginNodeDrag(core::NodeId id, QPointF position);
    void dragTranslate(QPointF position);
    void dragRotate(QPointF position);
    /// Where the ray under `position` meets the plane through `point` facing the camera.
    std::optional<glm::vec3> onViewPlane(QPointF position, glm::vec3 point) const;

    void drawVolume();
    /// Shows why this view cannot draw, in place of its title.
    void showDrawError(const QString& message);
    float interactiveScale() const;

    SceneDocument& m_document;
    GpuShare& m_gpuShare;
    core::ViewCamera m_camera;
    Tool m_tool = Tool::Select;
    std::unique_ptr<render::SceneRenderer> m_renderer;
    std::unique_ptr<render::VolumeRenderer> m_volumeRenderer;
    std::unique_ptr<render::SceneFrame> m_frame;
    QLabel* m_label;
    QString m_drawError;  // why the view cannot draw at all, or empty
    std::optional<NodeDrag> m_nodeDrag;
    std::optional<QPointF> m_cameraDragFrom;
    QTimer m_settle;  // fires when an interaction has paused
    bool m_interacting = false;
    double m_fullFrameMs = 0.0;  // the last full-resolution frame's time
    double m_smoothFrameMs = 30.0;
    float m_lastScale = 1.0f;
    Qt::MouseButton m_cameraButton = Qt::NoButton;
};

}  // namespace voxscope::ui
