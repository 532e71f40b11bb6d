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
/// DVR takes samples first .. count - 1 only: those before lie where nothing shows.
struct VoxelRay {
    glm::vec3 start;
    glm::vec3 step;
    glm::vec3 inverseStep;  // 1 / step, where step is not 0
    int count;
    int first = 0;
};

/// ceil(x) for |x| < 2^31: truncation towards zero, up one where that lost a positive fraction.
/// The baseline x86-64 build has no rounding instruction (SSE4.1), and std::ceil there is a
/// library sequence with branches, a sixth of a DVR frame's time in the brick walk.
inline int ceilToInt(float x) {
    const int truncated = int(x);
    return truncated + (float(truncated) < x ? 1 : 0);
}

/// The brick grid seen from a ray's samples: which brick a sample lies in, and the sample
/// indices where the ray leaves that brick. Brick b spans voxel coordinates [8b - 0.5, 8b + 7.5)
/// per axis (BrickGrid), so the leaps match the reference's, which it works out in local space.
class BrickWalk {
public:
    explicit BrickWalk(const BrickGrid& grid) : m_grid(grid), m_last(grid.brickCount() - 1) {}

    [[gnu::always_inline]] glm::ivec3 brickAt(glm::vec3 voxel) const {
        // floor and clamp: truncation is floor from 0 up, and below 0 both clamp to brick 0.
        const glm::vec3 brick = (voxel + 0.5f) * (1.0f / kSize);  // exact: a power of two
        return glm::ivec3(glm::clamp(brick, glm::vec3(0.0f), glm::vec3(m_last)));
    }

    std::size_t index(glm::ivec3 brick) const { return m_grid.index(brick); }
    const BrickGrid& grid() const { return m_grid; }

    /// The first sample after k beyond the brick, going forwards (at most ray.count); with a
    /// radius r, beyond the cube of bricks within r of it on each axis.
    [[gnu::always_inline]] int nextSampleAfter(const VoxelRay& ray, glm::ivec3 brick, int k,
                                               int radius = 0) const {
        float exit = float(ray.count);
        for (int axis = 0; axis < 3; ++axis) {
            const float step = ray.step[axis];
            if (step != 0.0f) {
                const float wall =
                    step > 0.0f ? boxLow(brick[axis] + radius + 1) : boxLow(brick[axis] - radius);
                exit = std::min(exit, (wall - ray.start[axis]) * ray.inverseStep[axis]);
            }
        }
        // Clamped: a brick clamped to the grid may lie behind the sample, far enough to overflow.
        return std::max(k + 1, ceilToInt(std::max(exit, float(k))));
    }

    /// The last sample before k in front of the brick, going backwards (at least -1).
    int previousSampleBefore(const VoxelRay& ray, glm::ivec3 brick, int k, int radius = 0) const {
        float entry = -1.0f;
        for (int axis = 0; axis < 3; ++axis) {
            const float step = ray.step[axis];
            if (step != 0.0f) {
                const float wall =
                    step > 0.0f ? boxLow(brick[axis] - radius) : boxLow(brick[axis] + radius + 1);
                entry = std::max(entry, (wall - ray.start[axis]) * ray.inverseStep[axis]);
            }
        }
        return std::min(k - 1, ceilToInt(std::min(entry, float(k))) - 1);
    }

    static float boxLow(int brick) { return float(brick) * kSize - 0.5f; }
    glm::ivec3 clamped(glm::ivec3 brick) const { return glm::clamp(brick, glm::ivec3(0), m_last); }

private:
    static constexpr float kSize = float(BrickGrid::kBrickSize);

    const BrickGrid& m_grid;
    glm::ivec3 m_last;
};

/// Walks a ray's bricks front to back one after the other (Amanatides and Woo's grid
/// traversal), so that going from a brick to the next costs a comparison and an addition
/// instead of BrickWalk's divisions. Brick edges are found in sample units; rounding can put
/// a sample lying within a hair of an edge into the neighbour brick, which is harmless since
/// a brick's range covers what samples half a voxel beyond it read.
class BrickCursor {
public:
    /// Starts in the brick of sample k.
    BrickCursor(const BrickWalk& walk, const VoxelRay& ray, int k) : m_walk(&walk) {
        const glm::vec3 voxel = ray.start + float(k) * ray.step;
        m_brick = glm::ivec3(glm::floor((voxel + 0.5f) / kSize));
        for (int axis = 0; axis < 3; ++axis) {
            const float step = ray.step[axis];
            if (step == 0.0f) {
                m_sign[axis] = 0;
                m_exit[axis] = std::numeric_limits<float>::infinity();
                m_delta[axis] = 0.0f;
                continue;
            }
            m_sign[axis] = step > 0.0f ? 1 : -1;
            const int wall = step > 0.0f ? m_brick[axis] + 1 : m_brick[axis];
            m_exit[axis] = (BrickWalk::boxLow(wall) - ray.start[axis]) * ray.inverseStep[axis];
            m_delta[axis] = kSize * std::abs(ray.inverseStep[axis]);
            if (!std::isfinite(m_exit[axis]) || !std::isfinite(m_delta[axis])) {
                // A step too small to invert crosses no wall within any ray's samples.
                m_sign[axis] = 0;
                m_exit[axis] = std::numeric_limits<float>::infinity();
                m_delta[axis] = 0.0f;
            }
        }
    }

    /// The brick, clamped to the grid (a sample on the volume's far face lies just past it).
    glm::ivec3 brick() const { return m_walk->clamped(m_brick); }

    /// One past the last sample in this brick, at most count: samples from the previous
    /// brick's end up to it lie in this brick (none where it is not beyond that end).
    int end(int count) const {
        const float exit = std::min({m_exit.x, m_exit.y, m_exit.z, float(count)});
        return ceilToInt(std::max(exit, 0.0f));
    }

    void advance() {
        const int axis =
            m_exit.x <= m_exit.y ? (m_exit.x <= m_exit.z ? 0 : 2) : (m_exit.y <= m_exit.z ? 1 : 2);
        m_brick[axis] += m_sign[axis];
        m_exit[axis] += m_delta[axis];
    }

private:
    static constexpr float kSize = float(BrickGrid::kBrickSize);
    const BrickWalk* m_walk;
    glm::ivec3 m_brick;
    glm::ivec3 m_sign;
    glm::vec3 m_exit;   // per axis, the sample parameter where the ray crosses the next wall
    glm::vec3 m_delta;  // per axis, samples per brick
};

}  // namespace voxscope::core
