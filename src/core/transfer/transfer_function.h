#pragma once

#include <array>
#include <glm/vec4.hpp>

#include "core/volume/value_domain.h"

namespace voxscope::core {

/// Which of the RGBA curves an edit touches (the editor's four check boxes).
struct Channels {
    bool red = false;
    bool green = false;
    bool blue = false;
    bool alpha = false;

    static constexpr Channels all() { return {true, true, true, true}; }
    /// component 0..3 = red, green, blue, alpha.
    bool has(int component) const;
};

/// The transfer function: 256 RGBA entries, each component in [0, 1] (contracts section 2).
/// Entry i sits at ValueDomain entry position i. Opacity is per unit distance of one voxel;
/// the renderer corrects it for its step. No Qt, no GL: the editor and the renderer share it.
class TransferFunction {
public:
    using Entries = std::array<glm::vec4, kTransferEntryCount>;

    /// Standard deviation, in entries, of the Gaussian that smooth() applies. Its kernel has
    /// 2 * kSmoothingRadius + 1 taps (3 sigma each side): one Smooth softens a hand-drawn curve
    /// without moving its features by more than a few entries.
    static constexpr float kSmoothingSigma = 2.0f;
    static constexpr int kSmoothingRadius = 6;

    /// The default ramp of the assignment: entry i = (i, i, i, i) / 255.
    TransferFunction();

    static glm::vec4 rampEntry(int index);

    const Entries& entries() const { return m_entries; }
    const glm::vec4& entry(int index) const { return m_entries[index]; }
    /// Components are clamped to [0, 1].
    void setEntry(int index, glm::vec4 rgba);

    /// Sets the chosen channels of every entry from fromEntry to toEntry (inclusive, either
    /// order) to the straight line between fromValue and toValue, so that a fast mouse stroke
    /// between two events leaves no gaps. Entries are clamped to [0, 255], values to [0, 1].
    void drawLine(int fromEntry, float fromValue, int toEntry, float toValue, Channels channels);

    /// Gaussian smoothing (kSmoothingSigma) of the chosen channels; at the borders the curve is
    /// extended with its end values, so a constant curve stays exactly constant.
    void smooth(Channels channels);

    /// Resets the chosen channels to the default ramp.
    void reset(Channels channels);

    /// The RGBA at a continuous entry position, linear between entries and clamped at the ends:
    /// what the GPU's linear 1D texture lookup at (position + 0.5) / 256 returns.
    glm::vec4 lookup(float entryPosition) const;
    /// The RGBA of a raw voxel value under a value domain.
    glm::vec4 classify(float value, ValueDomain domain) const {
        return lookup(domain.entryPosition(value));
    }

    /// 256 * 4 floats, RGBA interleaved: the 1D texture's upload layout.
    const float* data() const { return &m_entries[0].x; }

    bool operator==(const TransferFunction& other) const = default;

private:
    Entries m_entries;
};

}  // namespace voxscope::core
