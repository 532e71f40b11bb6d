#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "core/base/voxel_memory.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// The central-difference gradient at every voxel (h = 1 voxel per axis, clamped at the
/// borders, per unit of the smallest spacing), precomputed once per volume so that a shaded
/// sample reads one RGBA8 texel instead of six values. rgb holds the direction (n / 2 + 1 / 2),
/// a the length as a fraction of the volume's value range (max - min), square-root encoded so
/// that the faint gradients the kMinGradientLength threshold looks at keep their resolution.
/// The GPU filters these texels trilinearly (a GL_RGBA8 3D texture) and the CPU reference
/// does the same (sample()), then both decode with decodeGradient().
class GradientVolume {
public:
    /// 4 bytes each: volumes with more voxels get no precomputed gradients (1 GiB at most).
    static constexpr std::uint64_t kMaxVoxels = std::uint64_t(1) << 28;
    /// The most voxels a command precomputes gradients for in host memory unasked (stillVolume):
    /// 256^3, 64 MiB of texels. Measured with the fast CPU caster (bench --renderer cpu, 2
    /// cores): at 256^3 (foot.raw) precomputed frames were ~10 % faster; at 512 x 512 x 134
    /// (pancreas16, 35 M voxels) both took the same CPU time; at 512 x 512 x 536 (140 M) the
    /// frames on the fly took a third of the CPU time and 355 instead of 889 MB. Beyond it they
    /// would also be a second volume twice a 16-bit one's size.
    static constexpr std::uint64_t kMaxVoxelsByDefault = std::uint64_t(1) << 24;

    explicit GradientVolume(const Volume& volume);

    /// The texels of slices [zBegin, zEnd) into `texels` (X * Y * (zEnd - zBegin) of them), as
    /// the constructor makes them: for uploads a slab at a time, with no whole GradientVolume
    /// in host memory.
    static void encodeGradientSlab(const Volume& volume, int zBegin, int zEnd, glm::u8vec4* texels);
    /// valueRange() of the gradients of this volume.
    static float valueRangeFor(const Volume& volume);

    glm::ivec3 dims() const { return m_dims; }
    /// max - min of the volume (at least 1): decoded lengths are fractions of it.
    float valueRange() const { return m_valueRange; }
    /// Voxel x + X (y + Y z), as uploaded.
    const std::vector<glm::u8vec4>& texels() const { return m_texels; }

    /// The texels trilinearly filtered at a voxel coordinate (voxel i's centre at i), in [0, 1]
    /// per channel, clamped at the borders as GL_CLAMP_TO_EDGE.
    glm::vec4 sample(glm::vec3 voxel) const;

private:
    glm::ivec3 m_dims;
    float m_valueRange;
    std::vector<glm::u8vec4> m_texels;
    VoxelBytes m_held;
};

/// The gradient a filtered texel stands for, in fractions of the volume's value range per
/// voxel of the smallest spacing (mirrored by decodeGradient in shaders/ray_march.glsl).
glm::vec3 decodeGradient(glm::vec4 texel);

}  // namespace voxscope::core
