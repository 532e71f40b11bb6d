// The fast caster's maximum intensity projection: runs of samples in lanes between leaps over
// bricks whose largest value cannot raise the maximum.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cpu/fast/fast_march.h"
#include "core/cpu/ray_steps.h"
#include "core/volume/brick_grid.h"
#include "core/volume/trilinear_sampler.h"

namespace voxscope::core {

// The largest of maximum and samples k .. end - 1, stopping once it reaches `enough`, in lanes
// where they reach the voxels.
template <class T>
float FastMarch::runMaximum(const VoxelRay& ray, const TrilinearSampler<T>& sampler, int k, int end,
                            float maximum, float enough) const {
    if (!m_lanes) {
        for (; k < end && maximum < enough; ++k) {
            maximum = std::max(maximum, sampler.sample(ray.start + float(k) * ray.step));
        }
        return maximum;
    }
    while (k < end && maximum < enough) {
        const int count = std::min(end - k, simd::kMaxSamples);
        maximum = std::max(maximum, simd::maximumOfSamples(m_laneVoxels, ray, k, count));
        k += count;
    }
    return maximum;
}

namespace {

// One brick a ray's samples pass through: samples begin .. end - 1 and the brick's range.
struct BrickSpan {
    int begin;
    int end;
    ValueRange range;
};

// The bricks of a ray front to back, in a buffer each thread keeps, so that the MIP walks the
// grid once and reads the list twice.
const std::vector<BrickSpan>& bricksAlong(const BrickWalk& bricks, const VoxelRay& ray) {
    thread_local std::vector<BrickSpan> spans;
    spans.clear();
    BrickCursor cursor(bricks, ray, 0);
    for (int k = 0; k < ray.count; cursor.advance()) {
        const int end = cursor.end(ray.count);
        if (end > k) {
            spans.push_back({k, end, bricks.grid().range(cursor.brick())});
            k = end;
        }
    }
    return spans;
}

}  // namespace

// The reference's marchMip, with its leaps made wider. First a lower bound of the ray's
// maximum: every brick that holds one of its samples holds no value below its smallest
// (BrickGrid's ranges cover what a sample reads), and the samples of the brick with the largest
// value on the ray, taken first, are a likely maximum. Then a brick whose largest value beats
// neither the maximum so far nor that bound is leapt over, and so is the rest of a brick once
// the maximum reaches the brick's largest value. The skipped samples are no larger than the
// bound, and the bound is a brick minimum or a sample, no larger than the largest sample, so
// max(maximum, bound) is exactly the largest sample, as the reference finds it.
template <class T>
glm::vec4 FastMarch::marchMip(const VoxelRay& ray) const {
    if (ray.count == 0) {
        return glm::vec4(0.0f);
    }
    const TrilinearSampler<T> sampler(voxels<T>(), m_volume.dims());
    float maximum = -1.0f;
    if (!m_bricks) {
        maximum =
            runMaximum(ray, sampler, 0, ray.count, maximum, std::numeric_limits<float>::infinity());
    } else {
        const std::vector<BrickSpan>& spans = bricksAlong(*m_bricks, ray);
        float bound = -1.0f;
        const BrickSpan* best = nullptr;
        for (const BrickSpan& span : spans) {
            bound = std::max(bound, float(span.range.min));
            if (!best || span.range.max > best->range.max) {
                best = &span;
            }
        }
        if (best && m_mipTransparentUpTo < float(best->range.max)) {
            bound = runMaximum(ray, sampler, best->begin, best->end, bound, float(best->range.max));
        }
        // Bricks no brighter than the transparent values cannot change the picture either.
        const float leapUpTo = std::max(bound, m_mipTransparentUpTo);
        for (const BrickSpan& span : spans) {
            const float brickMax = float(span.range.max);
            if (brickMax > std::max(maximum, leapUpTo)) {
                maximum = runMaximum(ray, sampler, span.begin, span.end, maximum, brickMax);
            }
        }
        maximum = std::max(maximum, bound);
        if (maximum <= m_mipTransparentUpTo) {
            return glm::vec4(0.0f);  // what classify gives every value up to there
        }
    }
    const glm::vec4 rgba = m_function.classify(maximum, m_domain);
    return {glm::vec3(rgba) * rgba.a, rgba.a};
}

template glm::vec4 FastMarch::marchMip<std::uint8_t>(const VoxelRay& ray) const;
template glm::vec4 FastMarch::marchMip<std::uint16_t>(const VoxelRay& ray) const;

}  // namespace voxscope::core
