// Highway compiles this file once per instruction set (foreach_target.h re-includes it) and
// sampleValues / classifySamples call the best one the CPU has. Built with -ffp-contract=off
// (CMakeLists.txt): a fused multiply-add would round differently from the scalar path.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/cpu/fast/fast_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <cmath>
#include <cstdint>

#include "core/cpu/fast/fast_simd.h"

HWY_BEFORE_NAMESPACE();
namespace voxscope::core::simd {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;

// One lane's sample position in voxel coordinates: ray.start + float(k) * ray.step.
struct Position {
    VF x, y, z;
};

HWY_INLINE Position samplePosition(const VoxelRay& ray, int first) {
    const DF df;
    const VF k = hn::Iota(df, float(first));
    return {hn::Add(hn::Set(df, ray.start.x), hn::Mul(k, hn::Set(df, ray.step.x))),
            hn::Add(hn::Set(df, ray.start.y), hn::Mul(k, hn::Set(df, ray.step.y))),
            hn::Add(hn::Set(df, ray.start.z), hn::Mul(k, hn::Set(df, ray.step.z)))};
}

// TrilinearSampler::interpolate's lower corner (an element index), the steps to the upper
// neighbours (0 where the border clamps both to one voxel) and the weights.
struct Cell {
    VI corner;
    VI dx, dy, dz;
    VF fx, fy, fz;
    VI x, y, z;  // the corner's coordinates
};

// One axis of the cell: the clamped corner coordinate, its step to the neighbour and weight.
HWY_INLINE void cellAxis(VF voxel, int size, VI& low, VI& step, VF& weight) {
    const DF df;
    const DI di;
    // Truncation of voxel + 1, minus 1: the scalar sampler's floor.
    const VI i = hn::Sub(hn::ConvertTo(di, hn::Add(voxel, hn::Set(df, 1.0f))), hn::Set(di, 1));
    weight = hn::Sub(voxel, hn::ConvertTo(df, i));
    const VI last = hn::Set(di, size - 1);
    low = hn::Min(hn::Max(i, hn::Zero(di)), last);
    const VI high = hn::Min(hn::Max(hn::Add(i, hn::Set(di, 1)), hn::Zero(di)), last);
    step = hn::Sub(high, low);
}

HWY_INLINE Cell cellAt(const Position& p, glm::ivec3 dims) {
    const DI di;
    Cell cell;
    cellAxis(p.x, dims.x, cell.x, cell.dx, cell.fx);
    cellAxis(p.y, dims.y, cell.y, cell.dy, cell.fy);
    cellAxis(p.z, dims.z, cell.z, cell.dz, cell.fz);
    const VI strideY = hn::Set(di, dims.x);
    const VI strideZ = hn::Set(di, dims.x * dims.y);
    cell.dy = hn::Mul(cell.dy, strideY);
    cell.dz = hn::Mul(cell.dz, strideZ);
    cell.corner = hn::Add(hn::Add(cell.x, hn::Mul(cell.y, strideY)), hn::Mul(cell.z, strideZ));
    return cell;
}

// Whether the cell lies in a block where a sample may be visible (Voxels::visibleCellBlocks).
HWY_INLINE hn::Mask<DF> inVisibleCellBlock(const Voxels& voxels, const Cell& c) {
    static_assert(BrickGrid::kCellBlockSize == 4, "block coordinates by a shift of 2");
    const DF df;
    const DI di;
    const VI block =
        hn::Add(hn::Add(hn::ShiftRight<2>(c.x),
                        hn::Mul(hn::ShiftRight<2>(c.y), hn::Set(di, voxels.cellBlockCount.x))),
                hn::Mul(hn::ShiftRight<2>(c.z),
                        hn::Set(di, voxels.cellBlockCount.x * voxels.cellBlockCount.y)));
    const VI word = hn::GatherOffset(
        di, reinterpret_cast<const std::int32_t*>(voxels.visibleCellBlocks), block);
    return hn::RebindMask(df, hn::Ne(hn::And(word, hn::Set(di, 0xFF)), hn::Zero(di)));
}

HWY_INLINE VF lerp(VF a, VF b, VF t) { return hn::Add(a, hn::Mul(t, hn::Sub(b, a))); }

// The voxel at `index` and its +x neighbour (`dx` of 0: the same voxel), as floats: one
// 32-bit gather holds both, as 2 bytes or 2 shorts.
HWY_INLINE void voxelPair(const Voxels& voxels, VI index, VI dx, VF& at, VF& next) {
    const DF df;
    const DI di;
    const int bits = 8 * voxels.bytesPerVoxel;
    const VI mask = hn::Set(di, (1 << bits) - 1);
    const VI offset = voxels.bytesPerVoxel == 1 ? index : hn::Add(index, index);
    const VI word =
        hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(voxels.bytes), offset);
    const VI first = hn::And(word, mask);
    const VI second = hn::And(bits == 8 ? hn::ShiftRight<8>(word) : hn::ShiftRight<16>(word), mask);
    at = hn::ConvertTo(df, first);
    next = hn::ConvertTo(df, hn::IfThenElse(hn::Eq(dx, hn::Zero(di)), first, second));
}

HWY_INLINE VF trilinear(const Voxels& voxels, const Cell& c) {
    VF v000, v100, v010, v110, v001, v101, v011, v111;
    voxelPair(voxels, c.corner, c.dx, v000, v100);
    voxelPair(voxels, hn::Add(c.corner, c.dy), c.dx, v010, v110);
    voxelPair(voxels, hn::Add(c.corner, c.dz), c.dx, v001, v101);
    voxelPair(voxels, hn::Add(hn::Add(c.corner, c.dz), c.dy), c.dx, v011, v111);
    const VF x00 = lerp(v000, v100, c.fx);
    const VF x10 = lerp(v010, v110, c.fx);
    const VF x01 = lerp(v001, v101, c.fx);
    const VF x11 = lerp(v011, v111, c.fx);
    return lerp(lerp(x00, x10, c.fy), lerp(x01, x11, c.fy), c.fz);
}

HWY_INLINE VF trilinear(const Voxels& voxels, const Position& p) {
    return trilinear(voxels, cellAt(p, voxels.dims));
}

// Four channels of floats.
struct Quad {
    VF r, g, b, a;
};

HWY_INLINE Quad lerp(const Quad& p, const Quad& q, VF t) {
    return {lerp(p.r, q.r, t), lerp(p.g, q.g, t), lerp(p.b, q.b, t), lerp(p.a, q.a, t)};
}

// The RGBA8 texel at `index`, each channel as a float.
HWY_INLINE Quad texelAt(const std::uint8_t* texels, VI index) {
    const DF df;
    const DI di;
    const VI word = hn::GatherIndex(di, reinterpret_cast<const std::int32_t*>(texels), index);
    const VI byte = hn::Set(di, 0xFF);
    return {hn::ConvertTo(df, hn::And(word, byte)),
            hn::ConvertTo(df, hn::And(hn::ShiftRight<8>(word), byte)),
            hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(word), byte)),
            hn::ConvertTo(df, hn::And(hn::ShiftRight<24>(word), byte))};
}

struct Gradient {
    VF x, y, z;
};

// PrecomputedGradient: the filtered texel in [0, 1], decoded (decodeGradient), scaled. The
// texels lie on the voxels' grid: the value's cell is theirs.
HWY_INLINE Gradient precomputedGradient(const Shading& shading, const Cell& c) {
    const DF df;
    const std::uint8_t* texels = shading.gradientTexels;
    const VI y1 = hn::Add(c.corner, c.dy);
    const VI z1 = hn::Add(c.corner, c.dz);
    const VI zy1 = hn::Add(z1, c.dy);
    const Quad x00 =
        lerp(texelAt(texels, c.corner), texelAt(texels, hn::Add(c.corner, c.dx)), c.fx);
    const Quad x10 = lerp(texelAt(texels, y1), texelAt(texels, hn::Add(y1, c.dx)), c.fx);
    const Quad x01 = lerp(texelAt(texels, z1), texelAt(texels, hn::Add(z1, c.dx)), c.fx);
    const Quad x11 = lerp(texelAt(texels, zy1), texelAt(texels, hn::Add(zy1, c.dx)), c.fx);
    const Quad filtered = lerp(lerp(x00, x10, c.fy), lerp(x01, x11, c.fy), c.fz);
    const VF toUnit = hn::Set(df, 1.0f / 255.0f);
    const VF two = hn::Set(df, 2.0f);
    const VF one = hn::Set(df, 1.0f);
    const VF alpha = hn::Mul(filtered.a, toUnit);
    const VF length = hn::Mul(alpha, alpha);
    const VF scale = hn::Set(df, shading.gradientScale);
    const auto decode = [&](VF channel) HWY_ATTR {
        return hn::Mul(hn::Mul(hn::Sub(hn::Mul(hn::Mul(channel, toUnit), two), one), length),
                       scale);
    };
    return {decode(filtered.r), decode(filtered.g), decode(filtered.b)};
}

// OnTheFlyGradient: central differences of h voxels per axis.
HWY_INLINE Gradient centralDifferences(const Voxels& voxels, const Shading& shading,
                                       const Position& p) {
    const DF df;
    const VF h = hn::Set(df, shading.differenceStep);
    const VF zero = hn::Zero(df);
    const auto difference = [&](VF ox, VF oy, VF oz, float scale) HWY_ATTR {
        const VF ahead = trilinear(voxels, {hn::Add(p.x, ox), hn::Add(p.y, oy), hn::Add(p.z, oz)});
        const VF behind = trilinear(voxels, {hn::Sub(p.x, ox), hn::Sub(p.y, oy), hn::Sub(p.z, oz)});
        return hn::Mul(hn::Sub(ahead, behind), hn::Set(df, scale));
    };
    return {difference(h, zero, zero, shading.differenceScale.x),
            difference(zero, h, zero, shading.differenceScale.y),
            difference(zero, zero, h, shading.differenceScale.z)};
}

// SpecularPower: repeated squaring for a whole exponent, std::pow per lane otherwise.
HWY_INLINE VF specularPower(const Shading& shading, VF x) {
    const DF df;
    if (shading.wholeShininess < 0) {
        alignas(64) float lanes[kMaxSamples];
        hn::Store(x, df, lanes);
        for (std::size_t lane = 0; lane < hn::Lanes(df); ++lane) {
            lanes[lane] = std::pow(lanes[lane], shading.shininess);
        }
        return hn::Load(df, lanes);
    }
    VF result = hn::Set(df, 1.0f);
    VF square = x;
    for (int bits = shading.wholeShininess; bits != 0; bits >>= 1) {
        if (bits & 1) {
            result = hn::Mul(result, square);
        }
        square = hn::Mul(square, square);
    }
    return result;
}

// shade(): two-sided Phong with the headlight; unshaded where the gradient is too short.
HWY_INLINE void shade(const Shading& shading, const Gradient& g, Quad& colour) {
    const DF df;
    const auto dot = [](VF ax, VF ay, VF az, VF bx, VF by, VF bz) HWY_ATTR {
        return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
    };
    const VF length = hn::Sqrt(dot(g.x, g.y, g.z, g.x, g.y, g.z));
    const VF lx = hn::Set(df, shading.toLight.x);
    const VF ly = hn::Set(df, shading.toLight.y);
    const VF lz = hn::Set(df, shading.toLight.z);
    const auto lit = hn::Ge(length, hn::Set(df, shading.minGradientLength));
    // Where unlit the division is by a short length; its result is discarded.
    const VF safeLength = hn::IfThenElse(lit, length, hn::Set(df, 1.0f));
    const VF cosine = hn::Div(hn::Abs(dot(g.x, g.y, g.z, lx, ly, lz)), safeLength);
    const VF highlight = specularPower(
        shading,
        hn::Max(hn::Sub(hn::Mul(hn::Mul(hn::Set(df, 2.0f), cosine), cosine), hn::Set(df, 1.0f)),
                hn::Zero(df)));
    const VF light =
        hn::Add(hn::Set(df, shading.ambient), hn::Mul(hn::Set(df, shading.diffuse), cosine));
    const VF shine = hn::Mul(hn::Set(df, shading.specular), highlight);
    const VF one = hn::Set(df, 1.0f);
    const auto litChannel = [&](VF channel) HWY_ATTR {
        return hn::IfThenElse(lit, hn::Min(hn::Add(hn::Mul(channel, light), shine), one), channel);
    };
    colour.r = litChannel(colour.r);
    colour.g = litChannel(colour.g);
    colour.b = litChannel(colour.b);
}

// StepTransferTable::classify, one channel at a time: the node pair and the weight between.
struct Lookup {
    VI node;  // the lower node
    VI at;    // its first float
    VF f;
};

HWY_INLINE Lookup lookupOf(const Table& table, VF value) {
    const DF df;
    const DI di;
    const VF position =
        hn::Mul(hn::Sub(value, hn::Set(df, table.low)), hn::Set(df, table.nodesPerValue));
    const VF clamped = hn::Min(hn::Max(position, hn::Zero(df)), hn::Set(df, table.lastNode));
    const VI node = hn::ConvertTo(di, clamped);
    return {node, hn::ShiftLeft<2>(node),
            hn::Sub(clamped, hn::ConvertTo(df, node))};  // 4 floats a node
}

// The opacity channel from the table's opacities alone (the same floats as the nodes').
HWY_INLINE VF tableAlpha(const Table& table, const Lookup& lookup) {
    const DF df;
    const DI di;
    const VF a = hn::GatherIndex(df, table.alpha, lookup.node);
    const VF b = hn::GatherIndex(df, table.alpha, hn::Add(lookup.node, hn::Set(di, 1)));
    return lerp(a, b, lookup.f);
}

HWY_INLINE VF tableChannel(const Table& table, const Lookup& lookup, int channel) {
    const DF df;
    const DI di;
    const VF a = hn::GatherIndex(df, table.nodes, hn::Add(lookup.at, hn::Set(di, channel)));
    const VF b = hn::GatherIndex(df, table.nodes, hn::Add(lookup.at, hn::Set(di, channel + 4)));
    return lerp(a, b, lookup.f);
}

void SampleValues(const Voxels& voxels, const VoxelRay& ray, int first, int count, float* values) {
    const DF df;
    const int lanes = int(hn::Lanes(df));
    alignas(64) float all[kMaxSamples];
    for (int i = 0; i < count; i += lanes) {
        hn::Store(trilinear(voxels, samplePosition(ray, first + i)), df, all + i);
    }
    for (int i = 0; i < count; ++i) {
        values[i] = all[i];
    }
}

float MaximumOfSamples(const Voxels& voxels, const VoxelRay& ray, int first, int count) {
    const DF df;
    const int lanes = int(hn::Lanes(df));
    VF maximum = hn::Set(df, -1.0f);  // below every voxel value
    for (int i = 0; i < count; i += lanes) {
        const VF values = trilinear(voxels, samplePosition(ray, first + i));
        const auto taken = hn::FirstN(df, std::size_t(count - i));
        maximum = hn::Max(maximum, hn::IfThenElse(taken, values, maximum));
    }
    return hn::GetLane(hn::MaxOfLanes(df, maximum));
}

bool ClassifySamples(const Voxels& voxels, const Table& table, const Shading* shading,
                     const VoxelRay& ray, int first, int count, Samples& samples) {
    const DF df;
    const int lanes = int(hn::Lanes(df));
    bool anyVisible = false;
    const auto storeTransparent = [&](int i) HWY_ATTR {
        const VF zero = hn::Zero(df);
        hn::Store(zero, df, samples.r + i);
        hn::Store(zero, df, samples.g + i);
        hn::Store(zero, df, samples.b + i);
        hn::Store(zero, df, samples.a + i);
    };
    for (int i = 0; i < count; i += lanes) {
        const auto taken = hn::FirstN(df, std::size_t(count - i));
        const Position p = samplePosition(ray, first + i);
        const Cell cell = cellAt(p, voxels.dims);
        // Most samples in an occupied brick are often transparent (85 % on the foot under the
        // bench ramp): one gather of the blocks' flags, where every lane's block is invisible,
        // saves the voxels' and the table's gathers.
        if (voxels.visibleCellBlocks &&
            hn::AllFalse(df, hn::And(inVisibleCellBlock(voxels, cell), taken))) {
            storeTransparent(i);
            continue;
        }
        const Lookup lookup = lookupOf(table, trilinear(voxels, cell));
        // The opacity first: where it is 0, neither colour nor gradient is needed.
        const VF alpha = tableAlpha(table, lookup);
        const auto visible = hn::Gt(alpha, hn::Zero(df));
        if (hn::AllFalse(df, hn::And(visible, taken))) {
            storeTransparent(i);
            continue;
        }
        anyVisible = true;
        Quad rgba{tableChannel(table, lookup, 0), tableChannel(table, lookup, 1),
                  tableChannel(table, lookup, 2), alpha};
        if (shading) {
            const Gradient gradient = shading->gradientTexels
                                          ? precomputedGradient(*shading, cell)
                                          : centralDifferences(voxels, *shading, p);
            shade(*shading, gradient, rgba);
        }
        hn::Store(hn::IfThenElseZero(visible, rgba.r), df, samples.r + i);
        hn::Store(hn::IfThenElseZero(visible, rgba.g), df, samples.g + i);
        hn::Store(hn::IfThenElseZero(visible, rgba.b), df, samples.b + i);
        hn::Store(hn::IfThenElseZero(visible, rgba.a), df, samples.a + i);
    }
    return anyVisible;
}

}  // namespace HWY_NAMESPACE
}  // namespace voxscope::core::simd
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxscope::core::simd {

HWY_EXPORT(SampleValues);
HWY_EXPORT(ClassifySamples);
HWY_EXPORT(MaximumOfSamples);

float maximumOfSamples(const Voxels& voxels, const VoxelRay& ray, int first, int count) {
    return HWY_DYNAMIC_DISPATCH(MaximumOfSamples)(voxels, ray, first, count);
}

void sampleValues(const Voxels& voxels, const VoxelRay& ray, int first, int count, float* values) {
    HWY_DYNAMIC_DISPATCH(SampleValues)(voxels, ray, first, count, values);
}

bool classifySamples(const Voxels& voxels, const Table& table, const Shading* shading,
                     const VoxelRay& ray, int first, int count, Samples& samples) {
    return HWY_DYNAMIC_DISPATCH(ClassifySamples)(voxels, table, shading, ray, first, count,
                                                 samples);
}

}  // namespace voxscope::core::simd
#endif
