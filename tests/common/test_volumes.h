#pragma once

// Small volumes and settings whose pictures a person can work out by hand; shared by the
// CPU reference's unit tests and the GPU renderer's GL tests.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/scene/camera.h"
#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/volume.h"

namespace voxscope::test {

inline core::Volume constantVolume(glm::ivec3 dims, std::uint8_t value,
                                   glm::vec3 spacing = glm::vec3(1.0f)) {
    core::Volume volume(dims, spacing, core::VoxelType::UInt8);
    std::fill(volume.voxels8().begin(), volume.voxels8().end(), value);
    volume.updateValueRange();
    return volume;
}

inline core::TransferFunction constantFunction(glm::vec4 rgba) {
    core::TransferFunction function;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        function.setEntry(i, rgba);
    }
    return function;
}

/// 32^3 voxels of `outside`, with a ball of radius 8 voxels of `inside` at the centre.
inline core::Volume ballVolume(std::uint8_t inside, std::uint8_t outside) {
    core::Volume volume = constantVolume({32, 32, 32}, outside);
    for (int z = 0; z < 32; ++z) {
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                const glm::vec3 d = glm::vec3(x, y, z) - 15.5f;
                if (glm::dot(d, d) <= 8.0f * 8.0f) {
                    volume.voxels8()[volume.index(x, y, z)] = inside;
                }
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

/// A smooth blob: 255 exp(-r^2 / (2 * 8^2)) voxels about the centre of a 32^3 grid.
inline core::Volume gaussianBlob() {
    core::Volume volume({32, 32, 32}, glm::vec3(1.0f), core::VoxelType::UInt8);
    for (int z = 0; z < 32; ++z) {
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                const glm::vec3 d = glm::vec3(x, y, z) - 15.5f;
                const float value = 255.0f * std::exp(-glm::dot(d, d) / 128.0f);
                volume.voxels8()[volume.index(x, y, z)] = std::uint8_t(std::lround(value));
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

/// The ramp at a tenth of its opacity, so rays go deep into the volume.
inline core::TransferFunction faintRamp() {
    core::TransferFunction faint;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        faint.setEntry(i, {core::TransferFunction::rampEntry(i).r, 0.5f, 0.5f, 0.1f * i / 255.0f});
    }
    return faint;
}

/// Thin structures for empty-space skipping: one-voxel planes of 200 at x = 7, 16 and 23 (both
/// sides of brick borders) in an otherwise empty volume of `dims`, dims.x >= 24.
inline core::Volume thinPlanesVolume(glm::ivec3 dims) {
    core::Volume volume = constantVolume(dims, 0);
    for (int z = 0; z < dims.z; ++z) {
        for (int y = 0; y < dims.y; ++y) {
            for (const int x : {7, 16, 23}) {
                volume.voxels8()[volume.index(x, y, z)] = 200;
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

/// Orange, transparent below entry 20: it shows even the thin planes' blurred edges.
inline core::TransferFunction thinPlanesFunction() {
    core::TransferFunction function = constantFunction(glm::vec4(0.9f, 0.6f, 0.3f, 0.0f));
    for (int i = 20; i < core::kTransferEntryCount; ++i) {
        function.setEntry(i, {0.9f, 0.6f, 0.3f, 0.4f});
    }
    return function;
}

/// Head-on from +Z, orthographic: each ray runs straight along -z through the volume.
inline core::OrbitCamera headOn() {
    core::OrbitCamera camera;
    camera.azimuthDeg = 0.0f;
    camera.elevationDeg = 0.0f;
    camera.projection = core::Projection::Orthographic;
    return camera;
}

/// The eye at z = 0.2 inside a volume centred at the origin, looking towards -z.
inline core::OrbitCamera insideCamera() {
    core::OrbitCamera camera;
    camera.azimuthDeg = 0.0f;
    camera.elevationDeg = 0.0f;
    camera.distance = 0.2f;
    return camera;
}

inline core::RenderSettings unshaded() {
    core::RenderSettings settings;
    settings.shading = false;
    return settings;
}

/// Every entry distinct and partly opaque, so a wrong value shows in every channel.
inline core::TransferFunction distinctFunction() {
    core::TransferFunction function;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        const float f = float(i) / float(core::kTransferEntryCount - 1);
        function.setEntry(i, {f, 0.5f, 1.0f - f, 0.5f + 0.5f * f});
    }
    return function;
}

/// 32^3 of `value`, with the voxels of z in [first, end) set to `slab`.
inline core::Volume slabVolume(std::uint8_t value, std::uint8_t slab, int first, int end) {
    core::Volume volume({32, 32, 32}, glm::vec3(1.0f), core::VoxelType::UInt8);
    for (int z = 0; z < 32; ++z) {
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                volume.voxels8()[volume.index(x, y, z)] = z >= first && z < end ? slab : value;
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

}  // namespace voxscope::test
