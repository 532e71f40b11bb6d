#include "ui/views/cpu_frame_drawer.h"

#include <QElapsedTimer>
#include <QMetaObject>

#include "core/cpu/cpu_view_layers.h"

namespace voxscope::ui {

CpuFrameDrawer::~CpuFrameDrawer() {
    if (m_worker.joinable()) {
        m_worker.join();  // its queued result is dropped with this object's posted events
    }
}

QImage CpuFrameDrawer::toQImage(const core::Image& image) {
    QImage picture(image.width, image.height, QImage::Format_RGB888);
    for (int row = 0; row < image.height; ++row) {
        uchar* line = picture.scanLine(row);
        for (int column = 0; column < image.width; ++column) {
            const glm::vec4& pixel = image.at(column, row);
            for (int c = 0; c < 3; ++c) {
                line[3 * column + c] = core::toByte(pixel[c]);
            }
        }
    }
    return picture;
}

const core::Image& CpuFrameDrawer::averaged(const core::Image& image,
                                            const core::ViewFrame& frame) {
    if (frame.scale != 1.0f) {
        return image;  // an interaction's reduced frame stands alone
    }
    const bool sameSize = m_average.width == image.width && m_average.height == image.height;
    core::addToMean(m_average, image, sameSize ? int(frame.framesBefore) : 0);
    return m_average;
}

void CpuFrameDrawer::request(core::ViewFrame frame) {
    m_waiting = std::move(frame);
    if (!m_drawing) {
        startNext();
    }
}

void CpuFrameDrawer::startNext() {
    if (!m_waiting) {
        return;
    }
    if (m_worker.joinable()) {
        m_worker.join();  // the previous frame has reported already: it only has to end
    }
    m_drawing = true;
    m_worker = std::thread([this, frame = std::move(*m_waiting)]() mutable {
        QElapsedTimer timer;
        timer.start();
        QImage picture = toQImage(averaged(core::drawViewOnCpu(frame), frame));
        const double milliseconds = double(timer.nsecsElapsed()) / 1e6;
        // Before the frame is reported, not when the thread ends: once a view has its frame,
        // nothing of a volume closed meanwhile is held here.
        const float scale = frame.scale;
        frame = core::ViewFrame();
        QMetaObject::invokeMethod(
            this,
            [this, picture = std::move(picture), milliseconds, scale] {
                m_latest = picture;
                m_drawing = false;
                emit drawn(milliseconds, scale);
                startNext();
            },
            Qt::QueuedConnection);
    });
    m_waiting.reset();
}

}  // namespace voxscope::ui
