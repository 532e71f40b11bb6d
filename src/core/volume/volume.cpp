#include "core/volume/volume.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/base/check.h"
#include "core/volume/volume_scan.h"

namespace voxscope::core {

namespace {

// Buffers of at least one huge page are aligned to it and offered to the kernel's transparent
// huge pages (its "madvise" mode, Debian's default): filling a fresh 70 MB volume then takes 35
// page faults instead of 17,000, which were half of its load time.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// What allocateVoxels takes from the allocator for a buffer of `bytes`.
std::size_t allocatedBytes(std::size_t bytes) {
    return bytes >= kHugePageBytes ? (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes
                                   : std::max<std::size_t>(bytes, 1);
}

void* allocateVoxels(std::size_t bytes) {
    void* voxels = nullptr;
    if (bytes >= kHugePageBytes) {
        const std::size_t rounded = allocatedBytes(bytes);
        voxels = std::aligned_alloc(kHugePageBytes, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        if (voxels) {
            madvise(voxels, rounded, MADV_HUGEPAGE);  // a hint: failure only costs speed
        }
#endif
    } else {
        voxels = std::malloc(allocatedBytes(bytes));
    }
    if (!voxels) {
        throw std::bad_alloc();
    }
    return voxels;
}

}  // namespace

void Volume::FreeVoxels::operator()(void* voxels) const { std::free(voxels); }

int bytesPerVoxel(VoxelType type) { return type == VoxelType::UInt8 ? 1 : 2; }

int bitsPerVoxel(VoxelType type) { return 8 * bytesPerVoxel(type); }

Volume::Volume(glm::ivec3 dims, glm::vec3 spacing, VoxelType type)
    : m_dims(dims), m_spacing(spacing), m_type(type) {
    VOXSCOPE_CHECK(dims.x > 0 && dims.y > 0 && dims.z > 0);
    VOXSCOPE_CHECK(spacing.x > 0 && spacing.y > 0 && spacing.z > 0);
    void* voxels = allocateVoxels(byteCount() + kReadPadding);
    m_held = VoxelBytes(allocatedBytes(byteCount() + kReadPadding));
    std::memset(static_cast<std::byte*>(voxels) + byteCount(), 0, kReadPadding);
    if (type == VoxelType::UInt8) {
        m_voxels8.reset(static_cast<std::uint8_t*>(voxels));
    } else {
        m_voxels16.reset(static_cast<std::uint16_t*>(voxels));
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

std::span<const std::byte> Volume::bytes() const { return const_cast<Volume*>(this)->bytes(); }

std::span<std::uint8_t> Volume::voxels8() {
    VOXSCOPE_CHECK(m_type == VoxelType::UInt8);
    return {m_voxels8.get(), voxelCount()};
}

std::span<const std::uint8_t> Volume::voxels8() const {
    return const_cast<Volume*>(this)->voxels8();
}

std::span<std::uint16_t> Volume::voxels16() {
    VOXSCOPE_CHECK(m_type == VoxelType::UInt16);
    return {m_voxels16.get(), voxelCount()};
}

std::span<const std::uint16_t> Volume::voxels16() const {
    return const_cast<Volume*>(this)->voxels16();
}

std::uint16_t Volume::at(int x, int y, int z) const {
    VOXSCOPE_DCHECK(x >= 0 && y >= 0 && z >= 0 && x < m_dims.x && y < m_dims.y && z < m_dims.z);
    const std::uint64_t i = index(x, y, z);
    return m_type == VoxelType::UInt8 ? m_voxels8[i] : m_voxels16[i];
}

void Volume::updateValueRange() {
    m_scan = std::make_shared<const VolumeScan>(scanVolume(*this));
    m_noDataVoxels = m_noData ? m_scan->valueCounts.at(*m_noData) : 0;
    m_range = m_scan->valueRange(m_noData);
}

VolumeScan scanVolume(const Volume& volume) {
    return volume.visitVoxels([&](auto voxels) { return scanVoxels(voxels, volume.dims()); });
}

std::shared_ptr<const VolumeScan> scanOf(const Volume& volume) {
    return volume.scan() ? volume.scan() : std::make_shared<const VolumeScan>(scanVolume(volume));
}

glm::vec3 Volume::normalizedExtent() const {
    const glm::vec3 physical = glm::vec3(m_dims) * m_spacing;
    const float longest = std::max({physical.x, physical.y, physical.z});
    return physical / longest;
}

}  // namespace voxscope::core
