#pragma once

#include <cstdint>

namespace voxscope::core {

/// Host bytes held by voxel data: volume buffers, precomputed gradients, and the counts and
/// brick ranges of volume scans (each registers through a VoxelBytes member). What `voxscope
/// bench` reports as "peak_voxel_bytes", and what a memory budget will bound.
std::uint64_t voxelBytesHeld();
/// The most voxelBytesHeld() has been since the last resetPeakVoxelBytes() (or the start).
std::uint64_t peakVoxelBytes();
/// Starts a new peak from what is held now.
void resetPeakVoxelBytes();

/// A count of bytes in voxelBytesHeld() for as long as it lives: a copy counts them again, a
/// move hands them over.
class VoxelBytes {
public:
    VoxelBytes() = default;
    explicit VoxelBytes(std::uint64_t bytes);
    VoxelBytes(const VoxelBytes& other) : VoxelBytes(other.m_bytes) {}
    VoxelBytes(VoxelBytes&& other) noexcept;
    VoxelBytes& operator=(VoxelBytes other) noexcept;
    ~VoxelBytes();

    std::uint64_t bytes() const { return m_bytes; }

private:
    std::uint64_t m_bytes = 0;
};

}  // namespace voxscope::core
