#include "core/scene/frame_pacer.h"

#include <cmath>

namespace voxscope::core {

void FramePacer::interact(double nowMs) {
    m_interacting = true;
    m_settleAtMs = nowMs + kSettleMs;
}

void FramePacer::advance(double nowMs) {
    if (m_interacting && nowMs >= m_settleAtMs) {
        m_interacting = false;
        m_wanted = true;  // the full-quality frame
    }
}

float FramePacer::scale() const {
    if (!m_interacting || m_fullFrameMs <= m_smoothFrameMs) {
        return 1.0f;
    }
    return std::max(kMinInteractiveScale, float(std::sqrt(m_smoothFrameMs / m_fullFrameMs)));
}

bool FramePacer::refinementWanted(bool refinable) const {
    // Only on top of a full frame of the view as it is now (none is waiting to be drawn).
    return refinable && !m_interacting && !m_wanted && !m_inFlight && m_framesAveraged >= 1 &&
           m_framesAveraged < m_refineFrames &&
           double(m_framesAveraged) * m_fullFrameMs < kRefineBudgetMs;
}

std::optional<FramePacer::Frame> FramePacer::next(double nowMs, bool refinable) {
    advance(nowMs);
    if (m_wanted) {
        m_wanted = false;
        m_inFlight = true;
        const float now = scale();
        began(now);
        return Frame{now, 0};
    }
    if (refinementWanted(refinable)) {
        m_inFlight = true;
        return Frame{1.0f, m_framesAveraged++};
    }
    return std::nullopt;
}

void FramePacer::drawn(float scale, double milliseconds) {
    m_inFlight = false;
    m_lastScale = scale;
    if (scale == 1.0f) {
        m_fullFrameMs = milliseconds;
    }
}

std::optional<double> FramePacer::wakeAt(double nowMs, bool refinable) const {
    if (m_wanted || refinementWanted(refinable)) {
        return nowMs;
    }
    if (m_interacting) {
        return m_settleAtMs;
    }
    return std::nullopt;
}

}  // namespace voxscope::core
