#pragma once

#include <QImage>
#include <QObject>
#include <optional>
#include <thread>

#include "core/base/image.h"
#include "core/scene/view_frame.h"

namespace voxscope::ui {

/// Draws one view's CPU frames on a worker thread, so that the window keeps answering while a
/// frame takes its half second (a CpuSurface's frames): one frame at a time; a request made
/// meanwhile waits, and of those waiting only the newest is drawn. The picture arrives on the GUI
/// thread.
class CpuFrameDrawer : public QObject {
    Q_OBJECT

public:
    explicit CpuFrameDrawer(QObject* parent = nullptr) : QObject(parent) {}
    ~CpuFrameDrawer() override;  // waits for the frame being drawn

    /// Draws the frame (core::drawViewOnCpu); drawn() hands back its frame.scale.
    void request(core::ViewFrame frame);
    bool isDrawing() const { return m_drawing; }
    /// A frame is being drawn or waits to be.
    bool isBusy() const { return m_drawing || m_waiting.has_value(); }
    /// The newest finished picture (null before the first).
    const QImage& latest() const { return m_latest; }

    /// A core image as the 8-bit RGB picture a QPainter draws.
    static QImage toQImage(const core::Image& image);

signals:
    void drawn(double milliseconds, float scale);

private:
    void startNext();
    /// On the worker: a full-resolution image folded into the average of the frame.framesBefore
    /// before it, and that average; other images as they are.
    const core::Image& averaged(const core::Image& image, const core::ViewFrame& frame);

    std::optional<core::ViewFrame> m_waiting;
    bool m_drawing = false;
    QImage m_latest;
    core::Image m_average;  // of a still view's full frames; only the worker touches it
    std::thread m_worker;
};

}  // namespace voxscope::ui
