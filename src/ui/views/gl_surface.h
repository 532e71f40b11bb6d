#pragma once

#include "render/shared_volume.h"
#include "ui/views/view_surface.h"

class QOpenGLWidget;

namespace voxscope::ui {

class GlCanvas;

/// A view surface drawn with OpenGL (render::ViewRenderer) in a QOpenGLWidget that fills it.
/// The views' contexts form one share group, so the volume's textures (render::SharedVolume)
/// are uploaded once for all of them.
class GlSurface final : public SceneSurface {
    Q_OBJECT

public:
    GlSurface(render::SharedVolumeSlot& volumeSlot, QWidget* parent = nullptr);
    ~GlSurface() override;

    void draw(core::ViewFrame frame) override;
    QImage drawNow(core::ViewFrame frame) override;
    /// While a frame is drawn in bands (one a paint, on this thread); a frame drawn whole is
    /// drawn by the next paint.
    bool framePending() const override;
    std::optional<render::GpuLimits> gpuLimits() override;
    QString drawnWith() const override { return {}; }

    /// The OpenGL widget (tests look at its context).
    QOpenGLWidget* canvas() const;

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    GlCanvas* m_canvas;
};

}  // namespace voxscope::ui
