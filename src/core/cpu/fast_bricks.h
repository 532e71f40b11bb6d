#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

#include "core/volume/brick_grid.h"

namespace voxscope::core {

/// A ray's samples in voxel coordinates: sample k lies at start + k * step, k in [0, count).
struct VoxelRay {
    glm::vec3 start;
    glm::vec3 step;
    int count;
};

/// The brick grid seen from a ray's samples: which brick a sample lies in, and the sample
/// indices where the ray leaves that brick. Brick b spans voxel coordinates [8b - 0.5, 8b + 7.5)
/// per axis (BrickGrid), so the leaps match the reference's, which it works out in local space.
class BrickWalk {
public:
    explicit BrickWalk(const BrickGrid& grid) : m_grid(grid), m_last(grid.brickCount() - 1) {}

    glm::ivec3 brickAt(glm::vec3 voxel) const {
        const glm::ivec3 brick(glm::floor((voxel + 0.5f) / float(BrickGrid::kBrickSize)));
        return glm::clamp(brick, glm::ivec3(0), m_last);
    }

    std::size_t index(glm::ivec3 brick) const { return m_grid.index(brick); }
    const BrickGrid& grid() const { return m_grid; }

    /// The first sample after k beyond the brick, going forwards (at most ray.count).
    int nextSampleAfter(const VoxelRay& ray, glm::ivec3 brick, int k) const {
        float exit = float(ray.count);
        for (int axis = 0; axis < 3; ++axis) {
            const float step = ray.step[axis];
            if (step != 0.0f) {
                const float wall = boxLow(brick[axis]) + (step > 0.0f ? kSize : 0.0f);
                exit = std::min(exit, (wall - ray.start[axis]) / step);
            }
        }
        // Clamped: a brick clamped to the grid may lie behind the sample, far enough to overflow.
        return std::max(k + 1, int(std::ceil(std::max(exit, float(k)))));
    }

    /// The last sample before k in front of the brick, going backwards (at least -1).
    int previousSampleBefore(const VoxelRay& ray, glm::ivec3 brick, int k) const {
        float entry = -1.0f;
        for (int axis = 0; axis < 3; ++axis) {
            const float step = ray.step[axis];
            if (step != 0.0f) {
                const float wall = boxLow(brick[axis]) + (step > 0.0f ? 0.0f : kSize);
                entry = std::max(entry, (wall - ray.start[axis]) / step);
            }
        }
        return std::min(k - 1, int(std::ceil(std::min(entry, float(k)))) - 1);
    }

private:
    static constexpr float kSize = float(BrickGrid::kBrickSize);
    static float boxLow(int brick) { return float(brick) * kSize - 0.5f; }

    const BrickGrid& m_grid;
    glm::ivec3 m_last;
};

}  // namespace voxscope::core
