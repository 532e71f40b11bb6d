#pragma once

#include <algorithm>
#include <optional>

namespace voxscope::core {

/// When a view draws, and at what fraction of its resolution: requests coalesce into one frame;
/// while an interaction goes on, frames drop to the scale that keeps them near the smooth frame
/// time; once it pauses, one full frame follows, then (progressive refinement) jittered full
/// frames averaged into the picture while that is worthwhile. Times are milliseconds on any
/// steady clock the caller reads (a QTimer's in the application, a fake one in tests).
class FramePacer {
public:
    /// What to draw next: at `scale` of the resolution per side; with framesBefore above 0, a
    /// jittered refinement frame (jitter frame framesBefore) averaged into that many before it.
    struct Frame {
        float scale = 1.0f;
        unsigned framesBefore = 0;
        bool operator==(const Frame&) const = default;
    };

    static constexpr double kSettleMs = 200.0;  // an interaction pauses after this long idle
    static constexpr float kMinInteractiveScale = 0.25f;
    static constexpr unsigned kDefaultRefineFrames = 16;
    static constexpr double kRefineBudgetMs = 4000.0;

    /// The picture is out of date: one frame, however many requests come before it is given.
    void request() { m_wanted = true; }
    /// One step of an interaction (a drag, the wheel, a stroke elsewhere) at `nowMs`.
    void interact(double nowMs);
    /// Brings the pacer to `nowMs`: an interaction idle for kSettleMs ends and asks for its
    /// full frame.
    void advance(double nowMs);
    /// The frame to draw at `nowMs`, taken (given to the surface) by this call: the requested
    /// one, else a refinement frame where `refinable` (a volume to sample) once the frame
    /// before it was drawn (a surface keeps only the newest frame given, and each refinement
    /// frame averages into the ones before it).
    std::optional<Frame> next(double nowMs, bool refinable);
    /// A frame drawn outside next() (a grab) at the scale() of now: the still picture starts
    /// again from it.
    void began(float scale) { m_framesAveraged = scale == 1.0f ? 1 : 0; }
    /// The frame next() gave was not drawn after all (the view is hidden).
    void notDrawn() { m_inFlight = false; }
    /// A frame given is not drawn yet.
    bool awaitingDraw() const { return m_inFlight; }
    /// The surface drew a frame at `scale` in `milliseconds` (the newest given).
    void drawn(float scale, double milliseconds);
    /// When next() has something to give: now, the end of the interaction, or never until
    /// request() or interact().
    std::optional<double> wakeAt(double nowMs, bool refinable) const;

    /// The fraction of the resolution a frame given now is drawn at: the pixel count goes with
    /// the ray marcher's time, so each side scales by the square root of the time ratio.
    float scale() const;
    bool wanted() const { return m_wanted; }
    bool interacting() const { return m_interacting; }
    bool refinementWanted(bool refinable) const;
    void setSmoothFrameMs(double milliseconds) { m_smoothFrameMs = milliseconds; }
    void setRefineFrames(unsigned frames) { m_refineFrames = std::max(frames, 1u); }
    float lastScale() const { return m_lastScale; }
    double fullFrameMs() const { return m_fullFrameMs; }
    unsigned framesAveraged() const { return m_framesAveraged; }

private:
    bool m_wanted = true;  // a new view has no picture yet
    bool m_interacting = false;
    bool m_inFlight = false;  // a frame given is not drawn yet
    double m_settleAtMs = 0.0;
    double m_smoothFrameMs = 30.0;
    double m_fullFrameMs = 0.0;  // the last full-resolution frame's time
    float m_lastScale = 1.0f;
    unsigned m_refineFrames = kDefaultRefineFrames;
    unsigned m_framesAveraged = 0;  // full frames of the still picture given to the surface
};

}  // namespace voxscope::core
