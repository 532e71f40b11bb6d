#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QPoint>
#include <QTimer>
#include <QWidget>
#include <optional>
#include <utility>

#include "core/scene/frame_pacer.h"
#include "core/scene/view_camera.h"
#include "core/scene/view_frame.h"
#include "ui/views/interaction/interaction_list.h"
#include "ui/views/interaction/view_interaction.h"

class QComboBox;
class QLabel;

namespace voxscope::ui {

class SceneDocument;
class CutHandles;
class CutOverlay;
class LegendOverlay;
class OrientationOverlay;
class SliceCanvas;
class SliceView;
class SlicePlanesOverlay;
class SceneSurface;

/// One view of the scene. Its input goes to interaction objects (interaction/), tried in order:
/// in the 3D picture the peak pick (Ctrl + click), the crop and clip handles, the crosshair pick
/// (Shift + click in the perspective view), the node manipulator (left click and drag) and the
/// camera's navigation (right and middle drags, the wheel); over a slice the slice tools.
///
/// It draws on a SceneSurface that fills it (OpenGL, or the CPU where OpenGL 3.3 is missing):
/// for each frame, paced by a core::FramePacer, it builds a core::ViewFrame of the document,
/// its camera and its size and gives it to the surface, which reports back by signals. A 2D
/// view's slice is a second surface over it (SliceCanvas), given a core::SliceFrame whenever
/// the document's slice state changes.
class ViewportWidget : public QWidget, public ViewHost {
    Q_OBJECT

public:
    /// Takes ownership of the surface.
    ViewportWidget(SceneDocument& document, SceneSurface* surface, core::ViewKind kind,
                   QWidget* parent = nullptr);
    ~ViewportWidget() override;

    static constexpr glm::vec3 kBackground{0.17f, 0.18f, 0.20f};

    SceneSurface* surface() const { return m_surface; }
    /// Draws a frame now (at reduced resolution during an interaction) and returns it.
    QImage grabFramebuffer();
    /// Schedules a frame.
    void redraw();
    /// True while the picture the view shows is not yet the one its state asks for (a CPU
    /// surface's worker thread may still hold the document's volume).
    bool framePending() const;
    /// Width over height.
    float aspect() const;

    core::ViewCamera& camera() override { return m_camera; }
    const core::ViewCamera& camera() const { return m_camera; }
    void setCamera(const core::ViewCamera& camera);
    void setTool(Tool tool);

    core::Ray rayAt(QPointF point) const override;
    QPointF project(glm::vec3 world) const override;

    /// Called on every step of an interaction (a drag, the wheel, a transfer-function stroke):
    /// frames then render at reduced resolution when full ones are slow, and one full frame
    /// follows as soon as the interaction pauses.
    void noteInteraction() override;
    bool isInteracting() const { return m_pacer.interacting(); }
    /// The fraction of the resolution (per side) the last frame was drawn at.
    float lastFrameScale() const { return m_pacer.lastScale(); }
    static constexpr float kMinInteractiveScale = core::FramePacer::kMinInteractiveScale;
    /// Full frames slower than this are drawn in bands of about kBandMs each, so that the
    /// window answers the mouse and keys between them (core::ViewFrame::bandMs).
    static constexpr double kBandedAboveMs = 150.0;
    static constexpr double kBandMs = 40.0;
    /// The frame time (ms) interactive frames aim at: slower full frames drop to the
    /// resolution that should meet it, down to a quarter per side.
    void setSmoothFrameMs(double milliseconds) { m_pacer.setSmoothFrameMs(milliseconds); }
    /// Why this view cannot draw (no OpenGL 3.3, shaders that do not compile), or empty.
    QString drawError() const { return m_drawError; }
    /// The text in the view's corner: its title, or what went wrong.
    QString labelText() const;
    const OrientationOverlay& overlay() const { return *m_overlay; }
    const CutOverlay& cutOverlay() const { return *m_cutOverlay; }
    CutOverlay& cutOverlay() override { return *m_cutOverlay; }
    /// A 2D view's slice, over its scene while a plane is chosen in the corner's selector;
    /// null in the perspective view.
    SliceCanvas* sliceCanvas() const override { return m_sliceCanvas; }
    QComboBox* sliceSelector() const { return m_sliceSelector; }
    /// The perspective view's outlines of the slices the 2D views show; null in those.
    const SlicePlanesOverlay* slicePlanes() const { return m_slicePlanes; }
    /// The last full-resolution frame's time in milliseconds.
    double fullFrameMs() const { return m_pacer.fullFrameMs(); }

    /// Progressive refinement: once the view is still, up to this many full frames, each
    /// jittered on, are averaged into the picture (1: no refinement), for no more than about
    /// kRefineBudgetMs of drawing; any change starts again from one frame.
    void setRefineFrames(unsigned frames) { m_pacer.setRefineFrames(frames); }
    static constexpr unsigned kDefaultRefineFrames = core::FramePacer::kDefaultRefineFrames;
    static constexpr double kRefineBudgetMs = core::FramePacer::kRefineBudgetMs;
    /// Full frames averaged into the picture shown (or being drawn) now.
    unsigned framesAveraged() const { return m_pacer.framesAveraged(); }
    /// A frame is on its way, or refinement will ask for one more (once an interaction that
    /// goes on now pauses, too).
    bool refining() const {
        return m_pacer.interacting() || framePending() || m_pacer.awaitingDraw() || canRefine();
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

    /// Whether this view's interaction objects take the key now (ViewKeyRouter asks the view
    /// under the cursor before anyone else), and the key given to them.
    bool takesKey(const QKeyEvent& event);
    bool handleKey(const QKeyEvent& event);

signals:
    /// Milliseconds the last frame took, GPU work included.
    void frameTimed(double milliseconds);
    /// Ctrl+click on the volume: the value its ray shows most (core::halfOpacityValue), in data
    /// units, for a transfer-function peak there.
    void peakRequested(double dataValue);
    /// Ctrl+click on this view's slice (SliceCanvas::valueAt), in data units.
    void slicePeakRequested(double dataValue);
    void cameraChanged();
    /// The status bar's line for the point under the cursor over the slice (probeText); empty
    /// on leaving it.
    void sliceProbed(const QString& text);

protected:
    bool event(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    // ViewHost, for the interaction objects.
    QSizeF viewSize() const override { return size(); }
    void cameraMoved() override;
    void setSliceRuler(std::optional<std::pair<glm::dvec2, glm::dvec2>> ruler) override;
    void probe(const QString& text) override { emit sliceProbed(text); }
    void addPeak(double dataValue, const QElapsedTimer& clock, bool fromSlice) override;

    ViewContext context() { return {m_document, *this, m_tool}; }
    /// The objects that take the input now: the slice tools over a slice, else the scene's
    /// (the list with a gesture in progress keeps it to its end).
    InteractionList& interactions();
    void addInteractions(core::ViewKind kind);
    void connectDocument();

    glm::mat4 worldFromClip() const;
    void updateCutOverlay();
    void updateSlicePlanes();

    double nowMs() const { return double(m_clock.nsecsElapsed()) / 1e6; }
    /// The pacer's next wake-up to the timer.
    void schedule();
    /// On the timer: the frame the pacer gives now, if any.
    void pace();
    /// A refinement frame may be drawn: the pacer wants one, the surface is idle, and there is
    /// a volume to sample (the scene alone comes out the same every time).
    bool canRefine() const;
    /// What the surface draws next, at `scale` of the resolution.
    core::ViewFrame frame(float scale) const;
    void drawFrame(float scale);
    void drawRefinement(unsigned framesBefore);
    void frameDrawn(float scale, double milliseconds);
    void showDrawError(const QString& message);
    void showVolumeMessage(const QString& message);
    QString title() const;
    /// A line under the title on what the mode shows here; empty for none.
    QString projectionHint() const;

    SceneDocument& m_document;
    core::ViewCamera m_camera;
    Tool m_tool = Tool::Select;
    SceneSurface* m_surface;
    core::FramePacer m_pacer;
    QElapsedTimer m_clock;  // the pacer's milliseconds
    QTimer m_paceTimer;     // pace() when the pacer has something to give
    InteractionList m_sceneInteractions;
    InteractionList m_sliceInteractions;
    CutHandles* m_cutHandles = nullptr;  // in m_sceneInteractions
    QLabel* m_label;
    OrientationOverlay* m_overlay = nullptr;
    CutOverlay* m_cutOverlay = nullptr;
    SliceView* m_slice = nullptr;  // a 2D view's
    SliceCanvas* m_sliceCanvas = nullptr;
    QComboBox* m_sliceSelector = nullptr;
    SlicePlanesOverlay* m_slicePlanes = nullptr;
    QString m_drawError;      // why the view cannot draw at all, or empty
    QString m_volumeMessage;  // what the surface says of the volume, or empty (the title)
    LegendOverlay* m_legend = nullptr;
    QElapsedTimer m_peakClock;  // runs from a Ctrl+click until its frame is drawn
    std::optional<double> m_lastPeakMs;
};

}  // namespace voxscope::ui
