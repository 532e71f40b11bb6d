#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QPoint>
#include <QTimer>
#include <QWidget>
#include <algorithm>
#include <array>
#include <optional>

#include "core/scene/camera.h"
#include "core/scene/scene.h"
#include "core/scene/view_camera.h"
#include "core/scene/view_frame.h"
#include "ui/document/merge_key.h"
#include "ui/views/cut_overlay.h"

class QComboBox;
class QLabel;

namespace voxscope::ui {

class SceneDocument;
class CutOverlay;
class LegendOverlay;
class OrientationOverlay;
class SliceCanvas;
class SlicePlanesOverlay;
class ViewSurface;

/// What a left drag does: on a node, nothing (Select), move it (Translate) or turn it
/// (Rotate); with Crop, the crop box's faces and the clip plane show handles to drag.
enum class Tool { Select, Translate, Rotate, Crop };

/// One view of the scene. Left click picks; a left drag moves (Translate) or turns (Rotate)
/// the selected node; right drag orbits (perspective) or pans (orthographic); middle drag or
/// Shift + right drag pans; the wheel zooms.
///
/// It draws on a ViewSurface that fills it (OpenGL, or the CPU where OpenGL 3.3 is missing):
/// for each frame it builds a core::ViewFrame of the document, its camera and its size and
/// gives it to the surface, which reports back by signals.
class ViewportWidget : public QWidget {
    Q_OBJECT

public:
    /// Takes ownership of the surface.
    ViewportWidget(SceneDocument& document, ViewSurface* surface, core::ViewKind kind,
                   QWidget* parent = nullptr);
    ~ViewportWidget() override;

    static constexpr glm::vec3 kBackground{0.17f, 0.18f, 0.20f};

    ViewSurface* surface() const { return m_surface; }
    /// Draws a frame now (at reduced resolution during an interaction) and returns it.
    QImage grabFramebuffer();
    /// Schedules a frame.
    void redraw();
    /// True while the picture the view shows is not yet the one its state asks for (a CPU
    /// surface's worker thread may still hold the document's volume).
    bool framePending() const;
    /// Width over height.
    float aspect() const;

    core::ViewCamera& camera() { return m_camera; }
    const core::ViewCamera& camera() const { return m_camera; }
    void setCamera(const core::ViewCamera& camera);
    void setTool(Tool tool);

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
    /// Full frames slower than this are drawn in bands of about kBandMs each, so that the
    /// window answers the mouse and keys between them (core::ViewFrame::bandMs).
    static constexpr double kBandedAboveMs = 150.0;
    static constexpr double kBandMs = 40.0;
    /// The frame time (ms) interactive frames aim at: slower full frames drop to the
    /// resolution that should meet it, down to a quarter per side.
    void setSmoothFrameMs(double milliseconds) { m_smoothFrameMs = milliseconds; }
    /// Why this view cannot draw (no OpenGL 3.3, shaders that do not compile), or empty.
    QString drawError() const { return m_drawError; }
    /// The text in the view's corner: its title, or what went wrong.
    QString labelText() const;
    const OrientationOverlay& overlay() const { return *m_overlay; }
    const CutOverlay& cutOverlay() const { return *m_cutOverlay; }
    /// A 2D view's slice, over its scene while a plane is chosen in the corner's selector;
    /// null in the perspective view.
    SliceCanvas* sliceCanvas() const { return m_sliceCanvas; }
    QComboBox* sliceSelector() const { return m_sliceSelector; }
    /// The perspective view's outlines of the slices the 2D views show; null in those.
    const SlicePlanesOverlay* slicePlanes() const { return m_slicePlanes; }
    /// The last full-resolution frame's time in milliseconds.
    double fullFrameMs() const { return m_fullFrameMs; }

    /// Progressive refinement: once the view is still, up to this many full frames, each
    /// jittered on, are averaged into the picture (1: no refinement), for no more than about
    /// kRefineBudgetMs of drawing; any change starts again from one frame.
    void setRefineFrames(unsigned frames) { m_refineFrames = std::max(frames, 1u); }
    static constexpr unsigned kDefaultRefineFrames = 16;
    static constexpr double kRefineBudgetMs = 4000.0;
    /// Full frames averaged into the picture shown (or being drawn) now.
    unsigned framesAveraged() const { return m_framesAveraged; }
    /// A frame is on its way, or refinement will ask for one more (once an interaction that
    /// goes on now pauses, too).
    bool refining() const {
        return m_interacting || framePending() || m_refine.isActive() || refinementWanted();
    }

    /// Milliseconds from the last Ctrl+click's peak to the first frame drawn after it; none
    /// before one was drawn.
    std::optional<double> lastPeakMs() const { return m_lastPeakMs; }
    /// Times the next frame from `clock` (started at a click elsewhere: a slice view's peak),
    /// as a Ctrl+click in this view is timed: lastPeakMs and a line on stderr.
    void timeNextFrameFrom(const QElapsedTimer& clock) { m_peakClock = clock; }
    /// A slice of the volume covers the view (its 3D picture is hidden).
    bool showsSlice() const;
    /// The colour legend over the view (the perspective view has one; the others ignore it).
    void setLegendVisible(bool visible);
    bool legendVisible() const;

signals:
    /// Milliseconds the last frame took, GPU work included.
    void frameTimed(double milliseconds);
    /// Ctrl+click on the volume: the value its ray shows most (core::halfOpacityValue), in data
    /// units, for a transfer-function peak there.
    void peakRequested(double dataValue);
    /// Ctrl+click on this view's slice (SliceCanvas::peakRequested), in data units.
    void slicePeakRequested(double dataValue);
    void cameraChanged();

protected:
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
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
        MergeKey mergeKey;
    };
    // A drag of a crop face or of the clip plane (CutOverlay's handle numbers): the value it
    // moves (the face's fraction, the plane's distance) goes with the mouse's travel along the
    // handle's axis on the screen, `axis` pixels per unit of the value.
    struct CutDrag {
        int handle;
        float start;
        QPointF pressPosition;
        QPointF axis;
        MergeKey mergeKey;
    };
    glm::mat4 worldFromClip() const;
    /// The crop box and clip handles as the view shows them (none without the Crop tool or a
    /// loaded volume), and the screen axis of each handle (pixels per unit of its value).
    std::optional<CutOverlay::Shape> cutShape(std::array<QPointF, 7>* axes = nullptr) const;
    void updateCutOverlay();
    void updateSlicePlanes();
    /// Shift + click in the perspective view: the crosshair to where the ray first sees the
    /// volume, as picking finds it; false where it sees none.
    bool moveCrosshairAlong(const core::Ray& ray);
    void showSliceChoice();
    bool beginCutDrag(QPointF position);
    void dragCut(QPointF position);
    /// The fraction of the resolution (per side) to draw the next frame at.
    float frameScale() const;
    /// What the surface draws next, at `scale` of the resolution.
    core::ViewFrame frame(float scale) const;
    /// Gives the surface the frame the view's state asks for, once per burst of redraw().
    void drawFrame();
    void frameDrawn(float scale, double milliseconds);
    /// Ctrl+click: asks for a peak at the value under the point; false where the ray misses.
    bool requestPeakAt(QPointF point);
    /// The next jittered frame of a still view, averaged into its picture, while worthwhile.
    void refine();
    bool refinementWanted() const;
    void showDrawError(const QString& message);
    void showVolumeMessage(const QString& message);
    void beginNodeDrag(core::NodeId id, QPointF position);
    void dragTranslate(QPointF position);
    void dragRotate(QPointF position);
    /// Where the ray under `position` meets the plane through `point` facing the camera.
    std::optional<glm::vec3> onViewPlane(QPointF position, glm::vec3 point) const;

    QString title() const;

    SceneDocument& m_document;
    core::ViewCamera m_camera;
    Tool m_tool = Tool::Select;
    ViewSurface* m_surface;
    QTimer m_frameWanted;  // runs while the picture is out of date: drawFrame() on timeout
    QLabel* m_label;
    OrientationOverlay* m_overlay = nullptr;
    CutOverlay* m_cutOverlay = nullptr;
    SliceCanvas* m_sliceCanvas = nullptr;
    QComboBox* m_sliceSelector = nullptr;
    SlicePlanesOverlay* m_slicePlanes = nullptr;
    std::optional<CutDrag> m_cutDrag;
    QString m_drawError;  // why the view cannot draw at all, or empty
    std::optional<NodeDrag> m_nodeDrag;
    std::optional<QPointF> m_cameraDragFrom;
    QTimer m_settle;  // fires when an interaction has paused
    bool m_interacting = false;
    double m_fullFrameMs = 0.0;  // the last full-resolution frame's time
    double m_smoothFrameMs = 30.0;
    float m_lastScale = 1.0f;
    LegendOverlay* m_legend = nullptr;
    QElapsedTimer m_peakClock;  // runs from a Ctrl+click until its frame is drawn
    std::optional<double> m_lastPeakMs;
    unsigned m_refineFrames = kDefaultRefineFrames;
    unsigned m_framesAveraged = 0;  // full frames of the still picture given to the surface
    QTimer m_refine;                // the next refinement frame, after the event loop ran
    Qt::MouseButton m_cameraButton = Qt::NoButton;
};

}  // namespace voxscope::ui
