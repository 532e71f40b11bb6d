#include "core/volume/phantom.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <numbers>

namespace voxscope::core {

namespace {

struct Ellipsoid {
    glm::vec3 semiAxes;
    glm::vec3 centre;    // in the rotated frame, as the published table gives it
    glm::vec3 eulerDeg;  // phi, theta, psi
};

// Toft's table (The Radon Transform, 1996, pp. 199-200), as used by the common phantom3d code.
constexpr std::array<Ellipsoid, 10> kSheppLoganGeometry{{
    {{0.6900f, 0.920f, 0.810f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}},
    {{0.6624f, 0.874f, 0.780f}, {0.0f, -0.0184f, 0.0f}, {0.0f, 0.0f, 0.0f}},
    {{0.1100f, 0.310f, 0.220f}, {0.22f, 0.0f, 0.0f}, {-18.0f, 0.0f, 10.0f}},
    {{0.1600f, 0.410f, 0.280f}, {-0.22f, 0.0f, 0.0f}, {18.0f, 0.0f, 10.0f}},
    {{0.2100f, 0.250f, 0.410f}, {0.0f, 0.35f, -0.15f}, {0.0f, 0.0f, 0.0f}},
    {{0.0460f, 0.046f, 0.050f}, {0.0f, 0.1f, 0.25f}, {0.0f, 0.0f, 0.0f}},
    {{0.0460f, 0.046f, 0.050f}, {0.0f, -0.1f, 0.25f}, {0.0f, 0.0f, 0.0f}},
    {{0.0460f, 0.023f, 0.050f}, {-0.08f, -0.605f, 0.0f}, {0.0f, 0.0f, 0.0f}},
    {{0.0230f, 0.023f, 0.020f}, {0.0f, -0.606f, 0.0f}, {0.0f, 0.0f, 0.0f}},
    {{0.0230f, 0.046f, 0.020f}, {0.06f, -0.605f, 0.0f}, {0.0f, 0.0f, 0.0f}},
}};

constexpr std::array<float, 10> kOriginalDensity{1.0f,  -0.98f, -0.02f, -0.02f, 0.01f,
                                                 0.01f, 0.01f,  0.01f,  0.01f,  0.01f};
constexpr std::array<float, 10> kModifiedDensity{1.0f, -0.8f, -0.2f, -0.2f, 0.1f,
                                                 0.1f, 0.1f,  0.1f,  0.1f,  0.1f};

// The z-x-z Euler rotation of the published table; rows are applied to a point as in phantom3d.
glm::mat3 eulerRotation(glm::vec3 eulerDeg) {
    const glm::vec3 r = eulerDeg * float(std::numbers::pi / 180.0);
    const float cphi = std::cos(r.x), sphi = std::sin(r.x);
    const float ctheta = std::cos(r.y), stheta = std::sin(r.y);
    const float cpsi = std::cos(r.z), spsi = std::sin(r.z);
    // glm is column-major: each glm::vec3 below is a column; we build the transpose of the rows.
    const glm::vec3 row0{cpsi * cphi - ctheta * sphi * spsi, cpsi * sphi + ctheta * cphi * spsi,
                         spsi * stheta};
    const glm::vec3 row1{-spsi * cphi - ctheta * sphi * cpsi, -spsi * sphi + ctheta * cphi * cpsi,
                         cpsi * stheta};
    const glm::vec3 row2{stheta * sphi, -stheta * cphi, ctheta};
    return glm::transpose(glm::mat3(row0, row1, row2));
}

// The fraction of a voxel (side `voxel`, in the grid's [-1, 1] units) inside an ellipsoid, from
// the voxel centre's position q in the ellipsoid's unit-sphere frame (q = (R p - c) / a): its
// signed distance to the surface to first order, (|q| - 1) / |grad |q||, on a ramp one voxel
// wide. Sampling the indicator at the centre alone gives each surface voxel steps, which
// shading shows as concentric terraces ("wood grain") at any ray step; this partial volume
// gives the smooth surface the analytic phantom has. |grad |q|| = |q / a| / |q| (R is a
// rotation).
constexpr float kEdgeVoxels = 2.0f;
float coverage(glm::vec3 q, glm::vec3 semiAxes, float voxel) {
    const float radius = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const float slope = glm::length(q / semiAxes) / std::max(radius, 1e-6f);
    const float distance = (radius - 1.0f) / std::max(slope, 1e-6f);
    return std::clamp(0.5f - distance / (kEdgeVoxels * voxel), 0.0f, 1.0f);
}

// Voxel centre i of n, mapped into [-1, 1].
float gridCoordinate(int i, int n) { return (2.0f * float(i) + 1.0f) / float(n) - 1.0f; }

}  // namespace

Volume makeSheppLogan(int size, SheppLoganContrast contrast) {
    const auto& density =
        contrast == SheppLoganContrast::Original ? kOriginalDensity : kModifiedDensity;
    std::array<glm::mat3, 10> rotation;
    for (std::size_t k = 0; k < rotation.size(); ++k) {
        rotation[k] = eulerRotation(kSheppLoganGeometry[k].eulerDeg);
    }
    Volume volume({size, size, size}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt16);
    auto voxels = volume.voxels16();
    const float voxel = 2.0f / float(size);
    // Slices in parallel: 512^3 takes 16 s on one core, and each voxel is written once.
    tbb::parallel_for(0, size, [&](int z) {
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const glm::vec3 p{gridCoordinate(x, size), gridCoordinate(y, size),
                                  gridCoordinate(z, size)};
                float sum = 0.0f;
                for (std::size_t k = 0; k < kSheppLoganGeometry.size(); ++k) {
                    const Ellipsoid& e = kSheppLoganGeometry[k];
                    const glm::vec3 q = (rotation[k] * p - e.centre) / e.semiAxes;
                    sum += density[k] * coverage(q, e.semiAxes, voxel);
                }
                voxels[volume.index(x, y, z)] =
                    static_cast<std::uint16_t>(std::lround(std::max(0.0f, 1000.0f * sum)));
            }
        }
    });
    volume.updateValueRange();
    return volume;
}

Volume makeMarschnerLobb(int size) {
    constexpr double kFrequency = 6.0;  // f_M
    constexpr double kAlpha = 0.25;
    constexpr double kPi = std::numbers::pi;
    Volume volume({size, size, size}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
    auto voxels = volume.voxels8();
    for (int z = 0; z < size; ++z) {
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const double px = gridCoordinate(x, size), py = gridCoordinate(y, size),
                             pz = gridCoordinate(z, size);
                const double r = std::sqrt(px * px + py * py);
                const double rhoR = std::cos(2.0 * kPi * kFrequency * std::cos(kPi * r / 2.0));
                const double rho = (1.0 - std::sin(kPi * pz / 2.0) + kAlpha * (1.0 + rhoR)) /
                                   (2.0 * (1.0 + kAlpha));
                voxels[volume.index(x, y, z)] = static_cast<std::uint8_t>(std::lround(255.0 * rho));
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

}  // namespace voxscope::core
