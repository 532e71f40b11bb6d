#pragma once

#include "core/volume/volume.h"

namespace voxscope::core {

/// Ellipsoid densities of the 3D Shepp-Logan head phantom.
enum class SheppLoganContrast {
    Original,  // the published densities (1, -0.98, -0.02, -0.02, 0.01 x 6): a low-contrast test
    Modified,  // Toft's higher-contrast densities (1, -0.8, -0.2, -0.2, 0.1 x 6), easier to view
};

/// The 3D Shepp-Logan head phantom (Kak and Slaney's ten ellipsoids, geometry from Toft),
/// on a size^3 grid over [-1, 1]^3, +y up (the nose points at +y). 16-bit: voxel value =
/// round(1000 x summed density), so the skull is 1000. Each ellipsoid counts with the fraction
/// of the voxel inside it (a one-voxel ramp across its surface), so surfaces are smooth rather
/// than voxel steps; a voxel more than half a voxel inside or outside every surface has the
/// published density exactly.
Volume makeSheppLogan(int size, SheppLoganContrast contrast = SheppLoganContrast::Original);

/// The Marschner-Lobb test signal (f_M = 6, alpha = 0.25) over [-1, 1]^3, sampled at the voxel
/// centres of a size^3 grid; 8-bit: voxel value = round(255 x rho). At the classic 41^3 it is
/// barely above the Nyquist rate, which makes it the standard test of reconstruction filters.
Volume makeMarschnerLobb(int size);

}  // namespace voxscope::core
