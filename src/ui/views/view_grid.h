#pragma once

#include <QWidget>
#include <array>
#include <vector>

#include "core/scene/view_camera.h"
#include "render/shared_volume.h"
#include "ui/views/viewport_widget.h"

namespace voxscope::ui {

class SceneDocument;

/// The window's four views of the document (perspective, top, front, side) in a 2x2 grid, or
/// the one with focus alone; and what is done to all of them at once: the tool, framing, the
/// cameras. Every view draws on the same kind of surface: OpenGL, or the CPU.
class ViewGrid : public QWidget {
    Q_OBJECT

public:
    static constexpr int kViewCount = 4;

    /// cpuReason: why the views draw on the CPU, or empty for OpenGL.
    ViewGrid(SceneDocument& document, const QString& cpuReason, QWidget* parent = nullptr);

    ViewportWidget* viewport(int index) const { return m_viewports[index]; }
    /// The view with focus, or the perspective view.
    ViewportWidget* activeViewport() const;

    void setTool(Tool tool);
    /// One large view (the active one) or all four.
    void setSingleView(bool single);
    bool isSingleView() const { return m_singleView; }

    /// Every view framed on the selected node (on the whole scene with none selected).
    void frameSelection();
    /// Every view framed on the whole scene (its standard camera when empty).
    void frameAll();
    /// Frames on the whole scene only the views that do not show all of node `id` (a node just
    /// added): a view that shows it keeps its camera, so what the user sees there stays under
    /// the pointer.
    void frameAllWhereOutOfView(core::NodeId id);
    void resetCameras();
    /// The standard cameras, each framed on the whole scene (Home).
    void home();
    /// The perspective view from this direction (contracts section 1).
    void lookFrom(float azimuth, float elevation);
    std::vector<core::ViewCamera> cameras() const;
    /// One camera per view, in viewport order; false (nothing changed) for another count.
    bool setCameras(const std::vector<core::ViewCamera>& cameras);

    /// A visible view has a frame asked for and not yet shown.
    bool framesPending() const;
    /// Until no visible view has (a few seconds at most on two cores for the largest volumes
    /// drawn on the CPU), answering events meanwhile.
    void waitForFrames();

    /// View > Colour legend: the transfer function's legend in the perspective views.
    void setLegendVisible(bool visible);

signals:
    /// Milliseconds a view's last frame took.
    void frameTimed(double milliseconds);
    /// A view's Ctrl+click on the volume (ViewportWidget::peakRequested) or on a slice
    /// (slicePeakRequested).
    void peakRequested(double dataValue);

private:
    /// A slice view's Ctrl+click: the peak, and each visible 3D view times its next frame from
    /// the click (the picture that shows the peak; the slice shows it only through the function).
    void addPeakFromSlice(double dataValue);
    /// Every view on this sphere.
    void frame(glm::vec3 centre, float radius);

    SceneDocument& m_document;
    render::SharedVolumeSlot m_sharedVolume;  // the OpenGL surfaces' volume textures
    std::array<ViewportWidget*, kViewCount> m_viewports{};
    bool m_singleView = false;
};

}  // namespace voxscope::ui
