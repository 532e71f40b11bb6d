#include "core/transfer/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace voxscope::core {

namespace {

constexpr int kLastEntry = kTransferEntryCount - 1;

// NaN (a degenerate mouse mapping, say) becomes 0 rather than poisoning the table.
float clampUnit(float value) { return std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f); }

}  // namespace

bool Channels::has(int component) const {
    switch (component) {
        case 0:
            return red;
        case 1:
            return green;
        case 2:
            return blue;
        case 3:
            return alpha;
        default:
            return false;
    }
}

TransferFunction::TransferFunction() {
    for (int i = 0; i < kTransferEntryCount; ++i) {
        m_entries[i] = rampEntry(i);
    }
}

glm::vec4 TransferFunction::rampEntry(int index) { return glm::vec4(float(index) / kLastEntry); }

void TransferFunction::setEntry(int index, glm::vec4 rgba) {
    for (int c = 0; c < 4; ++c) {
        m_entries[index][c] = clampUnit(rgba[c]);
    }
}

void TransferFunction::drawLine(int fromEntry, float fromValue, int toEntry, float toValue,
                                Channels channels) {
    if (fromEntry > toEntry) {
        std::swap(fromEntry, toEntry);
        std::swap(fromValue, toValue);
    }
    const int span = toEntry - fromEntry;
    for (int i = std::max(fromEntry, 0); i <= std::min(toEntry, kLastEntry); ++i) {
        const float t = span == 0 ? 1.0f : float(i - fromEntry) / float(span);
        const float value = clampUnit(std::lerp(fromValue, toValue, t));
        for (int c = 0; c < 4; ++c) {
            if (channels.has(c)) {
                m_entries[i][c] = value;
            }
        }
    }
}

void TransferFunction::smooth(Channels channels) {
    std::array<double, 2 * kSmoothingRadius + 1> weights;
    double weightSum = 0.0;
    for (int k = -kSmoothingRadius; k <= kSmoothingRadius; ++k) {
        const double w = std::exp(-double(k * k) / (2.0 * kSmoothingSigma * kSmoothingSigma));
        weights[k + kSmoothingRadius] = w;
        weightSum += w;
    }
    const Entries source = m_entries;
    for (int c = 0; c < 4; ++c) {
        if (!channels.has(c)) {
            continue;
        }
        for (int i = 0; i < kTransferEntryCount; ++i) {
            double sum = 0.0;
            for (int k = -kSmoothingRadius; k <= kSmoothingRadius; ++k) {
                const int neighbour = std::clamp(i + k, 0, kLastEntry);
                sum += weights[k + kSmoothingRadius] * source[neighbour][c];
            }
            m_entries[i][c] = clampUnit(float(sum / weightSum));
        }
    }
}

void TransferFunction::reset(Channels channels) {
    for (int i = 0; i < kTransferEntryCount; ++i) {
        const glm::vec4 ramp = rampEntry(i);
        for (int c = 0; c < 4; ++c) {
            if (channels.has(c)) {
                m_entries[i][c] = ramp[c];
            }
        }
    }
}

glm::vec4 TransferFunction::lookup(float entryPosition) const {
    const float position =
        std::isnan(entryPosition) ? 0.0f : std::clamp(entryPosition, 0.0f, float(kLastEntry));
    const int below = std::min(int(position), kLastEntry - 1);
    const float t = position - float(below);
    return glm::mix(m_entries[below], m_entries[below + 1], t);
}

}  // namespace voxscope::core
