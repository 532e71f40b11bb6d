#pragma once

#include <QImage>
#include <QString>
#include <QWidget>
#include <optional>

#include "core/scene/view_frame.h"
#include "render/gpu_limits.h"

namespace voxscope::ui {

/// What a view draws on: given each frame as a value, it draws it and says so by signals; it
/// never asks its view anything. It fills its ViewportWidget, which keeps the mouse and the
/// keys: a surface takes no input. Scene surfaces (OpenGL, CPU) draw a core::ViewFrame; the
/// slice surface (SliceCanvas) a core::SliceFrame.
class ViewSurface : public QWidget {
    Q_OBJECT

public:
    explicit ViewSurface(QWidget* parent = nullptr);

    /// A frame given is not yet shown (a worker thread may still hold its data).
    virtual bool framePending() const = 0;
    /// A few words for the view's title: how it draws when that is not the usual way (empty
    /// for OpenGL).
    virtual QString drawnWith() const = 0;

signals:
    /// A frame drawn at `scale` of the resolution per side took this long, all of it.
    void frameDrawn(float scale, double milliseconds);
    /// The surface cannot draw at all, and why.
    void drawFailed(const QString& reason);
    /// Why the volume is not drawn (the scene still is); empty once it is again.
    void volumeMessage(const QString& message);
};

/// A surface that draws the scene and its volume (core::ViewFrame): with OpenGL or on the CPU.
class SceneSurface : public ViewSurface {
    Q_OBJECT

public:
    using ViewSurface::ViewSurface;

    /// Draws this frame soon (on the next paint, or on a worker thread); of frames given
    /// meanwhile only the newest is drawn.
    virtual void draw(core::ViewFrame frame) = 0;
    /// Draws this frame now, on this thread, and returns the picture.
    virtual QImage drawNow(core::ViewFrame frame) = 0;
    /// What the GPU holds, asked through this surface's context; nullopt where it draws
    /// without a GPU, or no context can be made.
    virtual std::optional<render::GpuLimits> gpuLimits() = 0;
};

}  // namespace voxscope::ui
