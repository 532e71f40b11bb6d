#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "core/cpu/fast/fast_bricks.h"

namespace voxscope::core::simd {

// The fast caster's per-sample work on a run of consecutive samples of one ray, in SIMD lanes
// (Highway, the widest instruction set the CPU has, chosen at run time). Each lane does what
// the scalar TrilinearSampler, StepTransferTable, PrecomputedGradient or OnTheFlyGradient and
// shade do for its sample, operation for operation and without fused multiply-adds, so a run
// gives the scalar path's values bit for bit, on every instruction set.

/// The most samples one call takes.
inline constexpr int kMaxSamples = 16;

/// A volume's voxels as the samplers read them.
struct Voxels {
    const std::uint8_t* bytes;  // x fastest; Volume::kReadPadding readable bytes past the end
    int bytesPerVoxel;          // 1 or 2 (little-endian unsigned)
    glm::ivec3 dims;
    // Per block of BrickGrid::kCellBlockSize^3 cells (by their lower corner), 0 where none of
    // the block's samples can classify to an opacity above 0, with 3 readable bytes past the
    // end; classifySamples skips a run of lanes that lies wholly in such blocks. Null: no test.
    const std::uint8_t* visibleCellBlocks = nullptr;
    glm::ivec3 cellBlockCount{0};
};

/// StepTransferTable's nodes and mapping.
struct Table {
    const float* nodes;  // RGBA per node, with the padding node
    const float* alpha;  // the nodes' opacities alone: a quarter of the bytes, so the
                         // opacity-first test's gathers stay in the first-level cache
    float low;
    float nodesPerValue;
    float lastNode;
};

/// How samples are shaded: the gradient source and the two-sided Phong headlight of shade().
struct Shading {
    const std::uint8_t* gradientTexels;  // GradientVolume's RGBA8 texels; null: central
                                         // differences of the voxels
    float gradientScale;                 // precomputed: PrecomputedGradient's scale
    glm::vec3 differenceScale;           // central differences: OnTheFlyGradient's scale
    float differenceStep;                // central differences: h, in voxels
    float ambient;
    float diffuse;
    float specular;
    float shininess;
    int wholeShininess;  // SpecularPower's whole exponent, -1 where it uses std::pow
    float minGradientLength;
    glm::vec3 toLight;
};

/// Classified samples, one array per channel.
struct Samples {
    alignas(64) float r[kMaxSamples];
    alignas(64) float g[kMaxSamples];
    alignas(64) float b[kMaxSamples];
    alignas(64) float a[kMaxSamples];
};

/// The trilinear values of samples first .. first + count - 1 (count <= kMaxSamples).
void sampleValues(const Voxels& voxels, const VoxelRay& ray, int first, int count, float* values);

/// The largest of those values (count <= kMaxSamples), -1 for no samples.
float maximumOfSamples(const Voxels& voxels, const VoxelRay& ray, int first, int count);

/// Those samples classified through the table (step-corrected, not premultiplied) and shaded
/// where `shading` is given; all zero where the opacity is 0, as the scalar sampleColour.
/// Returns whether any of them has an opacity above 0.
bool classifySamples(const Voxels& voxels, const Table& table, const Shading* shading,
                     const VoxelRay& ray, int first, int count, Samples& samples);

}  // namespace voxscope::core::simd
