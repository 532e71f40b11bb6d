#pragma once

// libepoxy must come before any Qt OpenGL header, which would otherwise pull in the system's
// GL/gl.h and clash with epoxy's own declarations (render's headers include epoxy).
#include <epoxy/gl.h>

#include <QOpenGLWidget>
#include <memory>

namespace voxscope::render {
class SceneFrame;
class SceneRenderer;
class VolumeRenderer;
}  // namespace voxscope::render

namespace voxscope::ui {

class GpuShare;
class ViewportWidget;

/// The OpenGL surface of a ViewportWidget, filling it: it draws the view's scene and volume
/// with the GPU renderers; the mouse and the keys go to the ViewportWidget underneath.
class GlViewCanvas : public QOpenGLWidget {
    Q_OBJECT

public:
    GlViewCanvas(ViewportWidget& view, GpuShare& gpuShare);
    ~GlViewCanvas() override;

protected:
    void initializeGL() override;
    void paintGL() override;

private:
    void releaseGl();
    void drawVolume();

    ViewportWidget& m_view;
    GpuShare& m_gpuShare;
    std::unique_ptr<render::SceneRenderer> m_renderer;
    std::unique_ptr<render::VolumeRenderer> m_volumeRenderer;
    std::unique_ptr<render::SceneFrame> m_frame;
};

}  // namespace voxscope::ui
