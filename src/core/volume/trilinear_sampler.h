#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace voxscope::core {

/// Trilinear reads of one x-fastest voxel array of T at voxel coordinates (voxel i's centre at
/// i), clamped at the borders as GL_CLAMP_TO_EDGE: what the reference's sampleVoxel returns,
/// with the strides computed once and the clamping only near the border.
template <class T>
class TrilinearSampler {
public:
    TrilinearSampler(const T* voxels, glm::ivec3 dims)
        : m_voxels(voxels),
          m_dims(dims),
          m_strideY(std::ptrdiff_t(dims.x)),
          m_strideZ(std::ptrdiff_t(dims.x) * dims.y) {}

    /// Calls fetch(corner, offsets) on the 8 neighbours' weights: the shared part of the scalar
    /// and the gradient reads. Returns the interpolated value of fetch's type.
    template <class Value, class Fetch>
    Value interpolate(glm::vec3 voxel, Fetch fetch) const {
        // Truncation is floor for voxel > -1, and cheaper than floor without SSE4.1; reads
        // further out are clamped to the border anyway.
        const glm::ivec3 i = glm::ivec3(voxel + 1.0f) - 1;
        const glm::vec3 f = voxel - glm::vec3(i);
        std::ptrdiff_t dx = 1;
        std::ptrdiff_t dy = m_strideY;
        std::ptrdiff_t dz = m_strideZ;
        glm::ivec3 i0 = i;
        if (i.x < 0 || i.y < 0 || i.z < 0 || i.x >= m_dims.x - 1 || i.y >= m_dims.y - 1 ||
            i.z >= m_dims.z - 1) [[unlikely]] {
            // At the border a corner and its neighbour may be the same voxel.
            const glm::ivec3 last = m_dims - 1;
            i0 = glm::clamp(i, glm::ivec3(0), last);
            const glm::ivec3 i1 = glm::clamp(i + 1, glm::ivec3(0), last);
            dx = i1.x - i0.x;
            dy = (i1.y - i0.y) * m_strideY;
            dz = (i1.z - i0.z) * m_strideZ;
        }
        const std::ptrdiff_t corner = i0.x + i0.y * m_strideY + i0.z * m_strideZ;
        const auto v = [&](std::ptrdiff_t offset) { return fetch(corner + offset); };
        const auto lerp = [](Value a, Value b, float t) { return a + t * (b - a); };
        const Value x00 = lerp(v(0), v(dx), f.x);
        const Value x10 = lerp(v(dy), v(dy + dx), f.x);
        const Value x01 = lerp(v(dz), v(dz + dx), f.x);
        const Value x11 = lerp(v(dz + dy), v(dz + dy + dx), f.x);
        return lerp(lerp(x00, x10, f.y), lerp(x01, x11, f.y), f.z);
    }

    float sample(glm::vec3 voxel) const {
        return interpolate<float>(voxel,
                                  [this](std::ptrdiff_t index) { return float(m_voxels[index]); });
    }

private:
    const T* m_voxels;
    glm::ivec3 m_dims;
    std::ptrdiff_t m_strideY;
    std::ptrdiff_t m_strideZ;
};

}  // namespace voxscope::core
