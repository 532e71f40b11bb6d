#include "core/base/voxel_memory.h"

#include <atomic>
#include <utility>

namespace voxscope::core {

namespace {

std::atomic<std::uint64_t> g_held{0};
std::atomic<std::uint64_t> g_peak{0};

void raisePeak(std::uint64_t held) {
    std::uint64_t peak = g_peak.load();
    while (held > peak && !g_peak.compare_exchange_weak(peak, held)) {
    }
}

}  // namespace

std::uint64_t voxelBytesHeld() { return g_held.load(); }

std::uint64_t peakVoxelBytes() { return g_peak.load(); }

void resetPeakVoxelBytes() { g_peak.store(g_held.load()); }

VoxelBytes::VoxelBytes(std::uint64_t bytes) : m_bytes(bytes) { raisePeak(g_held += bytes); }

VoxelBytes::VoxelBytes(VoxelBytes&& other) noexcept : m_bytes(std::exchange(other.m_bytes, 0)) {}

VoxelBytes& VoxelBytes::operator=(VoxelBytes other) noexcept {
    std::swap(m_bytes, other.m_bytes);
    return *this;
}

VoxelBytes::~VoxelBytes() { g_held -= m_bytes; }

}  // namespace voxscope::core
