#include "core/cpu/fast/fast_tables.h"

#include <cmath>

#include "core/cpu/ray_steps.h"

namespace voxscope::core {

StepTransferTable::StepTransferTable(const TransferFunction& function, ValueDomain domain,
                                     float stepVoxels)
    : m_nodes(std::size_t(kNodeCount) + 1),
      m_domain(domain),
      m_nodesPerValue(float(kLastNode) / (domain.high - domain.low)) {
    for (int node = 0; node < kNodeCount; ++node) {
        glm::vec4 rgba = function.lookup(float(node) / float(kSubEntries));
        // The reference's correctOpacity, so whole entries match it exactly.
        rgba.a = correctOpacity(rgba.a, stepVoxels);
        m_nodes[std::size_t(node)] = rgba;
    }
    m_nodes.back() = m_nodes[std::size_t(kNodeCount) - 1];
    m_alpha.reserve(m_nodes.size());
    for (const glm::vec4& node : m_nodes) {
        m_alpha.push_back(node.a);
    }
}

SpecularPower::SpecularPower(float shininess)
    : m_shininess(shininess),
      m_whole(shininess >= 0.0f && shininess <= 64.0f && std::floor(shininess) == shininess
                  ? int(shininess)
                  : -1) {}

}  // namespace voxscope::core
