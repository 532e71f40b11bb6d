#pragma once

#include <algorithm>
#include <cmath>
#include <glm/vec4.hpp>
#include <vector>

#include "core/cpu/fast/fast_simd.h"
#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

/// The transfer function resampled kSubEntries times per entry, with each node's opacity
/// corrected for the step: one lerp between two nodes replaces the reference's lookup and its
/// pow per sample. At whole entry positions it gives exactly the reference's value; between
/// them it interpolates the corrected opacity, which differs from correcting the interpolated
/// one by well under one 8-bit level.
class StepTransferTable {
public:
    static constexpr int kSubEntries = 16;  // a power of two: position * kSubEntries is exact

    StepTransferTable(const TransferFunction& function, ValueDomain domain, float stepVoxels);

    /// The step-corrected RGBA (not premultiplied) of a raw value.
    glm::vec4 classify(float value) const {
        const float position = (value - m_domain.low) * m_nodesPerValue;
        const float clamped = std::clamp(position, 0.0f, kLastNode);
        const int node = int(clamped);  // the padding node makes node + 1 safe at the end
        const float f = clamped - float(node);
        const glm::vec4& a = m_nodes[std::size_t(node)];
        const glm::vec4& b = m_nodes[std::size_t(node) + 1];
        return a + f * (b - a);
    }

    /// The same table for the SIMD lanes (simd::Table).
    simd::Table lanes() const {
        static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "nodes read as RGBA floats");
        return {&m_nodes.front().r, m_alpha.data(), m_domain.low, m_nodesPerValue, kLastNode};
    }

private:
    static constexpr int kNodeCount = (kTransferEntryCount - 1) * kSubEntries + 1;
    static constexpr float kLastNode = float(kNodeCount - 1);
    std::vector<glm::vec4> m_nodes;  // kNodeCount nodes and a copy of the last
    std::vector<float> m_alpha;      // m_nodes' opacities, for the lanes
    ValueDomain m_domain;
    float m_nodesPerValue;  // one division per frame instead of one per sample
};

/// x^shininess for x in [0, 1]: repeated squaring where the exponent is a small whole number
/// (VTK's default 10 is), std::pow otherwise; pow per shaded sample is a large share of its cost.
class SpecularPower {
public:
    explicit SpecularPower(float shininess);
    float operator()(float x) const {
        if (m_whole < 0) {
            return std::pow(x, m_shininess);
        }
        float result = 1.0f;
        float square = x;
        for (int bits = m_whole; bits != 0; bits >>= 1) {
            if (bits & 1) {
                result *= square;
            }
            square *= square;
        }
        return result;
    }

    float shininess() const { return m_shininess; }
    int wholeExponent() const { return m_whole; }

private:
    float m_shininess;
    int m_whole;  // the exponent when it is a whole number in [0, 64], else -1
};

}  // namespace voxscope::core
