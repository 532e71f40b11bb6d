#include "core/volume/gradient_volume.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <span>
#include <thread>

#include "core/volume/volume_geometry.h"

namespace voxscope::core {

namespace {

// Round to nearest, as GL's unorm conversion; plain arithmetic, not std::lround (a libm call
// that made the encoding several times slower).
std::uint8_t toUnorm8(float unit) {
    return std::uint8_t(std::clamp(unit, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// One voxel's texel from its gradient in fractions of the value range.
glm::u8vec4 encode(glm::vec3 gradient) {
    const float length = std::sqrt(glm::dot(gradient, gradient));
    const glm::vec3 direction = length > 0.0f ? gradient * (1.0f / length) : glm::vec3(0.0f);
    const glm::vec3 rgb = direction * 0.5f + 0.5f;
    return {toUnorm8(rgb.x), toUnorm8(rgb.y), toUnorm8(rgb.z), toUnorm8(std::sqrt(length))};
}

// Slices [zBegin, zEnd) of the texels, into `texels` from slice zBegin's first texel on.
template <class Voxel>
void encodeSlices(std::span<const Voxel> voxels, glm::ivec3 dims, glm::vec3 scale, int zBegin,
                  int zEnd, glm::u8vec4* texels) {
    const std::size_t row = std::size_t(dims.x), slice = row * std::size_t(dims.y);
    for (int z = zBegin; z < zEnd; ++z) {
        const std::size_t back = std::size_t(std::max(z - 1, 0)) * slice;
        const std::size_t front = std::size_t(std::min(z + 1, dims.z - 1)) * slice;
        glm::u8vec4* out = texels + std::size_t(z - zBegin) * slice;
        for (int y = 0; y < dims.y; ++y) {
            const std::size_t down = std::size_t(std::max(y - 1, 0)) * row;
            const std::size_t up = std::size_t(std::min(y + 1, dims.y - 1)) * row;
            const std::size_t here = std::size_t(z) * slice + std::size_t(y) * row;
            const std::size_t yz = std::size_t(y) * row, zOnly = std::size_t(z) * slice;
            for (int x = 0; x < dims.x; ++x) {
                const std::size_t left = std::size_t(std::max(x - 1, 0));
                const std::size_t right = std::size_t(std::min(x + 1, dims.x - 1));
                const glm::vec3 difference(
                    float(voxels[here + right]) - float(voxels[here + left]),
                    float(voxels[zOnly + up + x]) - float(voxels[zOnly + down + x]),
                    float(voxels[front + yz + x]) - float(voxels[back + yz + x]));
                out[yz + std::size_t(x)] = encode(difference * scale);
            }
        }
    }
}

// Slices [zBegin, zEnd) shared out over the hardware threads: 256^3 takes about 0.1 s on one
// core.
template <class Voxel>
void encodeSlab(std::span<const Voxel> voxels, glm::ivec3 dims, glm::vec3 spacingInMinSpacings,
                float valueRange, int zBegin, int zEnd, glm::u8vec4* texels) {
    // difference / (2 h spacing) / range, with h = 1
    const glm::vec3 scale = 1.0f / (2.0f * spacingInMinSpacings * valueRange);
    const std::size_t slice = std::size_t(dims.x) * std::size_t(dims.y);
    const int workers =
        std::clamp(int(std::thread::hardware_concurrency()), 1, std::max(zEnd - zBegin, 1));
    std::vector<std::jthread> pool;
    for (int worker = 0; worker < workers; ++worker) {
        const int from = zBegin + (zEnd - zBegin) * worker / workers;
        const int to = zBegin + (zEnd - zBegin) * (worker + 1) / workers;
        pool.emplace_back([&, from, to] {
            encodeSlices(voxels, dims, scale, from, to,
                         texels + std::size_t(from - zBegin) * slice);
        });
    }
}  // the pool joins here

float valueRangeOf(const Volume& volume) {
    return std::max(1.0f, float(volume.valueRange().max) - float(volume.valueRange().min));
}

}  // namespace

GradientVolume::GradientVolume(const Volume& volume)
    : m_dims(volume.dims()), m_valueRange(valueRangeOf(volume)) {
    m_texels.resize(volume.voxelCount());
    encodeGradientSlab(volume, 0, m_dims.z, m_texels.data());
    m_held = VoxelBytes(m_texels.size() * sizeof(glm::u8vec4));
}

float GradientVolume::valueRangeFor(const Volume& volume) { return valueRangeOf(volume); }

void GradientVolume::encodeGradientSlab(const Volume& volume, int zBegin, int zEnd,
                                        glm::u8vec4* texels) {
    const glm::vec3 spacing = VolumeGeometry(volume).spacingInMinSpacings;
    volume.visitVoxels([&](auto voxels) {
        encodeSlab(voxels, volume.dims(), spacing, valueRangeOf(volume), zBegin, zEnd, texels);
    });
}

glm::vec4 GradientVolume::sample(glm::vec3 voxel) const {
    const glm::ivec3 last = m_dims - 1;
    const glm::vec3 base = glm::floor(voxel);
    const glm::vec3 f = voxel - base;
    const glm::ivec3 i0 = glm::clamp(glm::ivec3(base), glm::ivec3(0), last);
    const glm::ivec3 i1 = glm::clamp(glm::ivec3(base) + 1, glm::ivec3(0), last);
    const auto t = [&](int x, int y, int z) {
        return glm::vec4(m_texels[(std::size_t(z) * m_dims.y + y) * m_dims.x + x]) / 255.0f;
    };
    const glm::vec4 x00 = glm::mix(t(i0.x, i0.y, i0.z), t(i1.x, i0.y, i0.z), f.x);
    const glm::vec4 x10 = glm::mix(t(i0.x, i1.y, i0.z), t(i1.x, i1.y, i0.z), f.x);
    const glm::vec4 x01 = glm::mix(t(i0.x, i0.y, i1.z), t(i1.x, i0.y, i1.z), f.x);
    const glm::vec4 x11 = glm::mix(t(i0.x, i1.y, i1.z), t(i1.x, i1.y, i1.z), f.x);
    return glm::mix(glm::mix(x00, x10, f.y), glm::mix(x01, x11, f.y), f.z);
}

glm::vec3 decodeGradient(glm::vec4 texel) {
    return (glm::vec3(texel) * 2.0f - 1.0f) * (texel.a * texel.a);
}

}  // namespace voxscope::core
