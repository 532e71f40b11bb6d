#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>

#include "core/base/voxel_memory.h"
#include "core/volume/patient_space.h"
#include "core/volume/value_range.h"

namespace voxscope::core {

enum class VoxelType : std::uint8_t { UInt8, UInt16 };

/// Bytes one voxel of this type occupies in memory and in a raw file.
int bytesPerVoxel(VoxelType type);
/// 8 or 16.
int bitsPerVoxel(VoxelType type);

struct VolumeScan;

/// A scalar volume on a regular grid: x fastest, then y, then z (the raw file order).
///
/// The voxel buffer is allocated once, uninitialised, by the constructor and filled in place by
/// loaders and generators; after filling, the owner calls updateValueRange(), which reads it once
/// for everything derived from all voxels (VolumeScan). Move-only: a volume
/// can be hundreds of megabytes, so a copy must be explicit (share a const Volume instead).
class Volume {
public:
    /// Preconditions: every dimension > 0, every spacing > 0 and finite (loaders check that).
    Volume(glm::ivec3 dims, glm::vec3 spacing, VoxelType type);

    /// Zero bytes after the last voxel that readers may load but never use: the fast caster's
    /// SIMD lanes read a voxel and its neighbour in one 4-byte gather.
    static constexpr std::size_t kReadPadding = 4;

    Volume(Volume&&) noexcept = default;
    Volume& operator=(Volume&&) noexcept = default;
    Volume(const Volume&) = delete;
    Volume& operator=(const Volume&) = delete;

    glm::ivec3 dims() const { return m_dims; }
    /// Distance between neighbouring voxel centres along x, y, z, in the file's physical unit.
    glm::vec3 spacing() const { return m_spacing; }
    VoxelType type() const { return m_type; }
    std::uint64_t voxelCount() const;
    std::uint64_t byteCount() const { return voxelCount() * bytesPerVoxel(m_type); }

    /// The raw buffer, for readers that fill it and for texture uploads.
    std::span<std::byte> bytes();
    std::span<const std::byte> bytes() const;
    /// Typed views; each requires the matching type().
    std::span<std::uint8_t> voxels8();
    std::span<const std::uint8_t> voxels8() const;
    std::span<std::uint16_t> voxels16();
    std::span<const std::uint16_t> voxels16() const;

    /// Calls f with the typed voxel span (std::span<const uint8_t> or std::span<const uint16_t>).
    template <class F>
    decltype(auto) visitVoxels(F&& f) const {
        return m_type == VoxelType::UInt8 ? f(voxels8()) : f(voxels16());
    }

    std::uint64_t index(int x, int y, int z) const {
        return (static_cast<std::uint64_t>(z) * m_dims.y + y) * m_dims.x + x;
    }
    /// The voxel at integer grid coordinates, in raw voxel units.
    std::uint16_t at(int x, int y, int z) const;

    /// Min and max over the buffer as of the last updateValueRange(), no-data voxels left out.
    ValueRange valueRange() const { return m_range; }
    /// Recomputes valueRange(), noDataVoxels() and scan() from the buffer (one pass,
    /// core::scanVolume). Call after filling or changing the buffer.
    void updateValueRange();
    /// The value counts and brick ranges as of the last updateValueRange(); null before it.
    /// Shared, so that the brick grids built on this volume hold them without a copy.
    const std::shared_ptr<const VolumeScan>& scan() const { return m_scan; }

    /// The stored value that means "no data" (a float file's NaN), if any: the value range, the
    /// histogram and the renderers leave such voxels out. Set it before updateValueRange().
    std::optional<std::uint16_t> noData() const { return m_noData; }
    void setNoData(std::optional<std::uint16_t> stored) { m_noData = stored; }
    /// How many voxels hold noData() as of the last updateValueRange(); 0 without one.
    std::uint64_t noDataVoxels() const { return m_noDataVoxels; }

    /// Size of the volume box in the node's local space (contracts section 1): physical size
    /// (dims x spacing) scaled so that the longest side is 1, aspect ratio kept.
    glm::vec3 normalizedExtent() const;

    /// The file's units for stored values (identity unless a medical reader set them).
    const DataUnits& units() const { return m_units; }
    void setUnits(const DataUnits& units) { m_units = units; }
    /// The grid's place in patient space; none for raw files and phantoms (no orientation).
    const std::optional<PatientPlacement>& patient() const { return m_patient; }
    void setPatient(const PatientPlacement& placement) { m_patient = placement; }

private:
    glm::ivec3 m_dims;
    glm::vec3 m_spacing;
    VoxelType m_type;
    ValueRange m_range;
    std::shared_ptr<const VolumeScan> m_scan;
    std::optional<std::uint16_t> m_noData;
    std::uint64_t m_noDataVoxels = 0;
    DataUnits m_units;
    std::optional<PatientPlacement> m_patient;
    struct FreeVoxels {
        void operator()(void* voxels) const;
    };
    // Exactly one of these holds the voxels, matching m_type. Left uninitialised, so a loader
    // writes each byte once (no zero-filling pass over hundreds of megabytes).
    std::unique_ptr<std::uint8_t[], FreeVoxels> m_voxels8;
    std::unique_ptr<std::uint16_t[], FreeVoxels> m_voxels16;
    VoxelBytes m_held;  // the buffer as allocated: padding and huge-page rounding included
};

/// One pass over the volume's voxels (core::scanVoxels, volume_scan.h).
VolumeScan scanVolume(const Volume& volume);
/// The volume's own scan; for a volume whose owner never called updateValueRange, a fresh one.
std::shared_ptr<const VolumeScan> scanOf(const Volume& volume);

}  // namespace voxscope::core
