#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "core/scene/camera.h"

namespace voxscope::core {

/// rayThroughPixel for every pixel of one image, with what a row or a column shares worked
/// out once: the same operations on the same values in GLM's order (mat4 * vec4 is
/// (m0 x + m1 y) + (m2 z + m3 w)), so the same rays bit for bit, for a fifth of the flops of
/// the two unprojections.
class PixelRays {
public:
    PixelRays(const glm::mat4& worldFromClip, int width, int height);

    /// The row's shared terms; then ray(column) for each pixel of it.
    class Row {
    public:
        Ray ray(int column) const;

    private:
        friend class PixelRays;
        const PixelRays* m_rays;
        glm::vec4 m_yTerm;     // m1 y
        glm::vec4 m_nearTerm;  // m2 (-1) + m3
        glm::vec4 m_farTerm;   // m2 + m3
    };
    Row row(int row) const;

private:
    glm::mat4 m_worldFromClip;
    std::vector<float> m_clipX;  // per column, rayThroughPoint's x
    float m_height;
};

}  // namespace voxscope::core
