// The ramp that the gradient-opacity tests check by hand, in the CPU reference
// (tests/unit/gradient_opacity_test.cpp) and on the GPU (tests/gl/gradient_opacity_gpu_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/transfer/gradient_opacity.h"
#include "core/volume/patient_space.h"
#include "core/volume/volume.h"

namespace voxscope::test {

// 32 x 16 x 8 voxels of spacing (2, 1, 1) mm holding v = 8 i along x: a slope of 8 data units
// per 2 mm, 4 per mm (times the units' scale), and none along y and z. Only the two x ends see
// less: central differences clamped at the border give half the slope at the last voxel's
// centre and a quarter at the box's face, half a voxel further out.
inline constexpr float kRampSlopePerMm = 4.0f;

inline core::Volume gradientRampVolume(core::DataUnits units = {}) {
    core::Volume volume({32, 16, 8}, {2.0f, 1.0f, 1.0f}, core::VoxelType::UInt8);
    for (int z = 0; z < 8; ++z) {
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 32; ++x) {
                volume.voxels8()[std::size_t(x + 32 * (y + 16 * z))] = std::uint8_t(8 * x);
            }
        }
    }
    volume.updateValueRange();
    volume.setUnits(units);
    return volume;
}

// Factor 0 below `edge` data units per mm, 1 from just above it.
inline core::GradientOpacity gradientStepAt(double edge) {
    return core::GradientOpacity::fromPoints(
        {{0.0, 0.0}, {edge, 0.0}, {edge * 1.01, 1.0}, {4 * edge, 1.0}});
}

}  // namespace voxscope::test
