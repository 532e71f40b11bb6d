#include "core/cpu/pixel_rays.h"

#include <glm/geometric.hpp>

namespace voxscope::core {

PixelRays::PixelRays(const glm::mat4& worldFromClip, int width, int height)
    : m_worldFromClip(worldFromClip), m_clipX(std::size_t(width)), m_height(float(height)) {
    for (int column = 0; column < width; ++column) {
        // rayThroughPoint's 2 x / width - 1 for x at the pixel's centre.
        m_clipX[std::size_t(column)] = 2.0f * (float(column) + 0.5f) / float(width) - 1.0f;
    }
}

PixelRays::Row PixelRays::row(int row) const {
    const glm::mat4& m = m_worldFromClip;
    const float y = 1.0f - 2.0f * (float(row) + 0.5f) / m_height;
    Row shared;
    shared.m_rays = this;
    shared.m_yTerm = m[1] * y;
    shared.m_nearTerm = m[2] * -1.0f + m[3] * 1.0f;
    shared.m_farTerm = m[2] * 1.0f + m[3] * 1.0f;
    return shared;
}

Ray PixelRays::Row::ray(int column) const {
    const glm::vec4 xy =
        m_rays->m_worldFromClip[0] * m_rays->m_clipX[std::size_t(column)] + m_yTerm;
    const glm::vec4 nearPoint = xy + m_nearTerm;
    const glm::vec4 farPoint = xy + m_farTerm;
    const glm::vec3 origin = glm::vec3(nearPoint) / nearPoint.w;
    const glm::vec3 end = glm::vec3(farPoint) / farPoint.w;
    return {origin, glm::normalize(end - origin)};
}

}  // namespace voxscope::core
