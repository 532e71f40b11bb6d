#include "core/io/medical/voxel_storage.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/base/check.h"

namespace voxscope::core::medical {

namespace {

constexpr double kLevels16 = 65535.0;

struct Span {
    double min = 0.0;
    double max = 0.0;
    bool integral = true;  // every value is a whole number (always so for integer types)
    std::uint64_t nans = 0;
};

// The file's bytes as values of T; memcpy per value, since the buffer need not be aligned.
template <class T>
T valueAt(std::span<const std::byte> bytes, std::size_t i) {
    T value;
    std::memcpy(&value, bytes.data() + i * sizeof(T), sizeof(T));
    return value;
}

// Infinities count as the finite end they lie beyond (NaN, no data, is stored apart).
double clampedToSpan(double value, const Span& span) {
    return std::isinf(value) ? (value > 0 ? span.max : span.min) : value;
}

template <class T>
Span spanOf(std::span<const std::byte> bytes, std::size_t count) {
    Span span{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), true};
    for (std::size_t i = 0; i < count; ++i) {
        const double v = double(valueAt<T>(bytes, i));
        if (!std::isfinite(v)) {
            span.nans += std::isnan(v) ? 1 : 0;
            continue;
        }
        span.min = std::min(span.min, v);
        span.max = std::max(span.max, v);
        if constexpr (std::is_floating_point_v<T>) {
            span.integral = span.integral && v == std::floor(v);
        }
    }
    if (span.min > span.max) {  // nothing finite at all
        span = Span{0.0, 0.0, true, span.nans};
    }
    return span;
}

// stored = round((value - base) * factor), for both the exact shift (factor 1) and rounding;
// with a reserved no-data level, NaN is stored as 0 and every other value one above.
// Integers of up to 32 bits are exact in a double, and so is their difference from the whole
// base: with factor 1 the shift is done in integers, to the same result as lround.
template <class T, class S>
void storeAs(std::span<const std::byte> bytes, const Span& span, double base, double factor,
             bool noDataLevel, std::span<S> out) {
    if constexpr (std::is_integral_v<T> && sizeof(T) <= 4) {
        if (factor == 1.0) {
            const auto whole = std::int64_t(base);
            for (std::size_t i = 0; i < out.size(); ++i) {
                out[i] = static_cast<S>(std::int64_t(valueAt<T>(bytes, i)) - whole);
            }
            return;
        }
    }
    const long above = noDataLevel ? 1 : 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double v = double(valueAt<T>(bytes, i));
        out[i] =
            std::isnan(v)
                ? S(0)
                : static_cast<S>(std::lround((clampedToSpan(v, span) - base) * factor) + above);
    }
}

// The in-place form of storeTyped for 8- and 16-bit integers (factor 1): the buffer holds the
// file's values bit for bit; unsigned ones stay, signed ones are shifted by their minimum.
template <class T, class S>
DataUnits storeInPlaceAs(std::span<S> voxels, DataUnits fileUnits) {
    static_assert(sizeof(T) == sizeof(S) && std::is_unsigned_v<S>);
    double base = 0.0;
    if constexpr (std::is_signed_v<T>) {
        T low = std::numeric_limits<T>::max();
        for (const S bits : voxels) {
            low = std::min(low, std::bit_cast<T>(bits));
        }
        if (voxels.empty()) {
            low = 0;  // spanOf's empty span
        }
        // value - low lies in 0 .. 2^bits - 1: the difference modulo 2^bits is exact.
        const auto lowBits = std::bit_cast<S>(low);
        for (S& bits : voxels) {
            bits = static_cast<S>(bits - lowBits);
        }
        base = double(low);
    }
    return {fileUnits.value(base), fileUnits.scale * 1.0};
}

template <class T>
StoredVoxels storeTyped(std::span<const std::byte> bytes, glm::ivec3 dims, glm::vec3 spacing,
                        DataUnits fileUnits) {
    const std::size_t count = std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
    VOXSCOPE_CHECK(bytes.size() >= count * sizeof(T));
    const Span span = spanOf<T>(bytes, count);
    const double range = span.max - span.min;
    const bool eightBit = sizeof(T) == 1;
    // Unsigned 8- and 16-bit values are stored as they are, like a raw file's.
    const bool keep = eightBit ? std::is_unsigned_v<T> : (std::is_same_v<T, std::uint16_t>);
    const double base = keep ? 0.0 : span.min;
    // NaN (floats only) takes stored 0 for itself; the values keep the levels above it.
    const bool noDataLevel = span.nans > 0;
    const double levels = kLevels16 - (noDataLevel ? 1.0 : 0.0);
    const bool exact = (span.integral || range == 0.0) && range <= levels;
    const double factor = exact ? 1.0 : levels / range;

    StoredVoxels stored{Volume(dims, spacing, eightBit ? VoxelType::UInt8 : VoxelType::UInt16), {}};
    if (eightBit) {
        storeAs<T>(bytes, span, base, 1.0, false, stored.volume.voxels8());
    } else {
        storeAs<T>(bytes, span, base, factor, noDataLevel, stored.volume.voxels16());
    }
    const double step = 1.0 / factor;
    const double storedZero = noDataLevel ? base - step : base;
    stored.volume.setUnits({fileUnits.value(storedZero), fileUnits.scale * step});
    if (noDataLevel) {
        stored.volume.setNoData(std::uint16_t{0});
    }
    if (!exact) {
        stored.precision = "rounded to " + std::to_string(std::int64_t(levels) + 1) +
                           " levels: steps of " + std::to_string(std::abs(fileUnits.scale * step)) +
                           " in data units";
    }
    stored.volume.updateValueRange();
    return stored;
}

}  // namespace

std::string_view fileVoxelTypeName(FileVoxelType type) {
    // In FileVoxelType's order.
    constexpr std::array<std::string_view, 10> kNames{"uint8",   "int8",   "uint16", "int16",
                                                      "uint32",  "int32",  "uint64", "int64",
                                                      "float32", "float64"};
    const auto index = std::size_t(type);
    return index < kNames.size() ? kNames[index] : "unknown";
}

int fileVoxelBytes(FileVoxelType type) {
    switch (type) {
        case FileVoxelType::UInt8:
        case FileVoxelType::Int8:
            return 1;
        case FileVoxelType::UInt16:
        case FileVoxelType::Int16:
            return 2;
        case FileVoxelType::UInt32:
        case FileVoxelType::Int32:
        case FileVoxelType::Float32:
            return 4;
        case FileVoxelType::UInt64:
        case FileVoxelType::Int64:
        case FileVoxelType::Float64:
            return 8;
    }
    return 1;
}

bool storesInPlace(FileVoxelType type) {
    return type == FileVoxelType::UInt8 || type == FileVoxelType::Int8 ||
           type == FileVoxelType::UInt16 || type == FileVoxelType::Int16;
}

VoxelType inPlaceStorage(FileVoxelType type) {
    VOXSCOPE_CHECK(storesInPlace(type));
    return fileVoxelBytes(type) == 1 ? VoxelType::UInt8 : VoxelType::UInt16;
}

StoredVoxels storeInPlace(Volume volume, FileVoxelType type, DataUnits fileUnits) {
    VOXSCOPE_CHECK(volume.type() == inPlaceStorage(type));
    DataUnits units;
    switch (type) {
        case FileVoxelType::UInt8:
            units = storeInPlaceAs<std::uint8_t>(volume.voxels8(), fileUnits);
            break;
        case FileVoxelType::Int8:
            units = storeInPlaceAs<std::int8_t>(volume.voxels8(), fileUnits);
            break;
        case FileVoxelType::UInt16:
            units = storeInPlaceAs<std::uint16_t>(volume.voxels16(), fileUnits);
            break;
        case FileVoxelType::Int16:
            units = storeInPlaceAs<std::int16_t>(volume.voxels16(), fileUnits);
            break;
        default:
            VOXSCOPE_CHECK(false);
    }
    StoredVoxels stored{std::move(volume), {}};
    stored.volume.setUnits(units);
    stored.volume.updateValueRange();
    return stored;
}

StoredVoxels storeVoxels(std::span<const std::byte> fileVoxels, FileVoxelType type, glm::ivec3 dims,
                         glm::vec3 spacing, DataUnits fileUnits) {
    switch (type) {
        case FileVoxelType::UInt8:
            return storeTyped<std::uint8_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::Int8:
            return storeTyped<std::int8_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::UInt16:
            return storeTyped<std::uint16_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::Int16:
            return storeTyped<std::int16_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::UInt32:
            return storeTyped<std::uint32_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::Int32:
            return storeTyped<std::int32_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::UInt64:
            return storeTyped<std::uint64_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::Int64:
            return storeTyped<std::int64_t>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::Float32:
            return storeTyped<float>(fileVoxels, dims, spacing, fileUnits);
        case FileVoxelType::Float64:
            return storeTyped<double>(fileVoxels, dims, spacing, fileUnits);
    }
    return storeTyped<std::uint8_t>(fileVoxels, dims, spacing, fileUnits);
}

}  // namespace voxscope::core::medical
