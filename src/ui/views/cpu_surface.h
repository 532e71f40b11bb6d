#pragma once

#include "ui/views/view_surface.h"

namespace voxscope::ui {

class CpuFrameDrawer;

/// A view surface drawn on the CPU (core::drawViewOnCpu: the CPU reference's picture of the
/// same scene, volume and settings), on a worker thread so that the window keeps answering;
/// until a frame arrives it shows the last one, scaled to its size meanwhile. For where
/// OpenGL 3.3 is missing, or --renderer cpu.
class CpuSurface final : public SceneSurface {
    Q_OBJECT

public:
    explicit CpuSurface(QWidget* parent = nullptr);
    ~CpuSurface() override;

    void draw(core::ViewFrame frame) override;
    QImage drawNow(core::ViewFrame frame) override;
    bool framePending() const override;
    std::optional<render::GpuLimits> gpuLimits() override { return std::nullopt; }
    /// Short: the view's title ("Top (CPU)") must clear the slice selector in its corner; the
    /// status bar says why the views draw on the CPU.
    QString drawnWith() const override { return tr("CPU"); }

    /// A frame is being drawn on the worker thread now.
    bool isDrawing() const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    CpuFrameDrawer* m_drawer;
    glm::vec3 m_background{0.0f};  // of the newest frame, painted before the first arrives
};

}  // namespace voxscope::ui
