#include "core/volume.h"

#include <algorithm>

#include "core/check.h"

namespace voxscope::core {

int bytesPerVoxel(VoxelType type) { return type == VoxelType::UInt8 ? 1 : 2; }

int bitsPerVoxel(VoxelType type) { return 8 * bytesPerVoxel(type); }

Volume::Volume(glm::ivec3 dims, glm::vec3 spacing, VoxelType type)
    : m_dims(dims), m_spacing(spacing), m_type(type) {
    VOXSCOPE_CHECK(dims.x > 0 && dims.y > 0 && dims.z > 0);
    VOXSCOPE_CHECK(spacing.x > 0 && spacing.y > 0 && spacing.z > 0);
    if (type == VoxelType::UInt8) {
        m_voxels8 = std::make_unique_for_overwrite<std::uint8_t[]>(voxelCount());
    } else {
        m_voxels16 = std::make_unique_for_overwrite<std::uint16_t[]>(voxelCount());
    }
}

std::uint64_t Volume::voxelCount() const {
    return static_cast<std::uint64_t>(m_dims.x) * m_dims.y * m_dims.z;
}

std::span<std::byte> Volume::bytes() {
    auto* data = m_type == VoxelType::UInt8 ? reinterpret_cast<std::byte*>(m_voxels8.get())
                                            : reinterpret_cast<std::byte*>(m_voxels16.get());
    return {data, byteCount()};
}

std::span<const std::byte> Volume::bytes() const {
    return const_cast<Volume*>(this)->bytes();
}

std::span<std::uint8_t> Volume::voxels8() {
    VOXSCOPE_CHECK(m_type == VoxelType::UInt8);
    return {m_voxels8.get(), voxelCount()};
}

std::span<const std::uint8_t> Volume::voxels8() const {
    VOXSCOPE_CHECK(m_type == VoxelType::UInt8);
    return {m_voxels8.get(), voxelCount()};
}

std::span<std::uint16_t> Volume::voxels16() {
    VOXSCOPE_CHECK(m_type == VoxelType::UInt16);
    return {m_voxels16.get(), voxelCount()};
}

std::span<const std::uint16_t> Volume::voxels16() const {
    VOXSCOPE_CHECK(m_type == VoxelType::UInt16);
    return {m_voxels16.get(), voxelCount()};
}

std::uint16_t Volume::at(int x, int y, int z) const {
    VOXSCOPE_DCHECK(x >= 0 && y >= 0 && z >= 0 && x < m_dims.x && y < m_dims.y && z < m_dims.z);
    const std::uint64_t i = index(x, y, z);
    return m_type == VoxelType::UInt8 ? m_voxels8[i] : m_voxels16[i];
}

void Volume::updateValueRange() {
    m_range = visitVoxels([](auto voxels) {
        // A plain loop over values (not std::minmax_element's iterators) so the compiler
        // vectorises it: this pass runs over every voxel of every loaded volume.
        auto lowest = voxels[0];
        auto highest = voxels[0];
        for (const auto value : voxels) {
            lowest = std::min(lowest, value);
            highest = std::max(highest, value);
        }
        return ValueRange{lowest, highest};
    });
}

glm::vec3 Volume::normalizedExtent() const {
    const glm::vec3 physical = glm::vec3(m_dims) * m_spacing;
    const float longest = std::max({physical.x, physical.y, physical.z});
    return physical / longest;
}

}  // namespace voxscope::core
