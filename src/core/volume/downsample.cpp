#include "core/volume/downsample.h"

#include <algorithm>
#include <vector>

#include "core/base/check.h"
#include "core/base/progress.h"

namespace voxscope::core {

namespace {

int ceilDiv(int a, int b) { return (a + b - 1) / b; }

std::uint64_t byteCountOf(glm::ivec3 dims, VoxelType type) {
    return std::uint64_t(dims.x) * std::uint64_t(dims.y) * std::uint64_t(dims.z) *
           std::uint64_t(bytesPerVoxel(type));
}

// Reads the source once, in file order: each input row adds into the sums of the output row
// its y and z fall in, and a finished output row is divided by its block sizes.
template <class Voxel>
void boxFilter(std::span<const Voxel> in, glm::ivec3 inDims, glm::ivec3 factors,
               std::span<Voxel> out, glm::ivec3 outDims, const DownsampleProgress& progress) {
    std::vector<std::uint64_t> sums(std::size_t(outDims.x));
    for (int oz = 0; oz < outDims.z; ++oz) {
        // Asked once a slice of the copy: often enough for a Cancel to be heard at once (a slice
        // reads factors.z slices of the source), rare enough to cost nothing.
        if (progress && !progress(double(oz) / outDims.z)) {
            throw LoadCancelled();
        }
        const int z0 = oz * factors.z, z1 = std::min(z0 + factors.z, inDims.z);
        for (int oy = 0; oy < outDims.y; ++oy) {
            const int y0 = oy * factors.y, y1 = std::min(y0 + factors.y, inDims.y);
            std::fill(sums.begin(), sums.end(), 0);
            for (int z = z0; z < z1; ++z) {
                for (int y = y0; y < y1; ++y) {
                    const Voxel* row = in.data() + (std::size_t(z) * inDims.y + y) * inDims.x;
                    for (int ox = 0; ox < outDims.x; ++ox) {
                        const int x0 = ox * factors.x, x1 = std::min(x0 + factors.x, inDims.x);
                        std::uint64_t sum = 0;
                        for (int x = x0; x < x1; ++x) {
                            sum += row[x];
                        }
                        sums[std::size_t(ox)] += sum;
                    }
                }
            }
            const std::uint64_t rows = std::uint64_t(z1 - z0) * std::uint64_t(y1 - y0);
            Voxel* outRow = out.data() + (std::size_t(oz) * outDims.y + oy) * outDims.x;
            for (int ox = 0; ox < outDims.x; ++ox) {
                const int x0 = ox * factors.x, x1 = std::min(x0 + factors.x, inDims.x);
                const std::uint64_t count = rows * std::uint64_t(x1 - x0);
                outRow[ox] = Voxel((sums[std::size_t(ox)] + count / 2) / count);
            }
        }
    }
    if (progress) {
        progress(1.0);  // done: a false now has nothing left to stop
    }
}

}  // namespace

glm::ivec3 downsampledDims(glm::ivec3 dims, glm::ivec3 factors) {
    return {ceilDiv(dims.x, factors.x), ceilDiv(dims.y, factors.y), ceilDiv(dims.z, factors.z)};
}

bool fitsBudget(glm::ivec3 dims, VoxelType type, const TextureBudget& budget) {
    const bool sidesFit =
        dims.x <= budget.maxSide && dims.y <= budget.maxSide && dims.z <= budget.maxSide;
    return sidesFit && (!budget.maxBytes || byteCountOf(dims, type) <= *budget.maxBytes);
}

glm::ivec3 downsampleFactorsToFit(glm::ivec3 dims, VoxelType type, const TextureBudget& budget) {
    const int maxSide = std::max(budget.maxSide, 1);
    glm::ivec3 factors{ceilDiv(dims.x, maxSide), ceilDiv(dims.y, maxSide),
                       ceilDiv(dims.z, maxSide)};
    while (budget.maxBytes &&
           byteCountOf(downsampledDims(dims, factors), type) > *budget.maxBytes) {
        const glm::ivec3 sides = downsampledDims(dims, factors);
        if (sides == glm::ivec3(1)) {
            break;  // one voxel is as small as it gets
        }
        // The axis with the most voxels left; on a tie the first of x, y, z.
        int axis = 0;
        for (int a = 1; a < 3; ++a) {
            axis = sides[a] > sides[axis] ? a : axis;
        }
        // The next factor that actually removes a voxel along that axis.
        while (downsampledDims(dims, factors)[axis] == sides[axis]) {
            ++factors[axis];
        }
    }
    return factors;
}

Volume downsample(const Volume& volume, glm::ivec3 factors, const DownsampleProgress& progress) {
    VOXSCOPE_CHECK(factors.x >= 1 && factors.y >= 1 && factors.z >= 1);
    const glm::ivec3 inDims = volume.dims();
    const glm::ivec3 outDims = downsampledDims(inDims, factors);
    const glm::vec3 spacing = volume.spacing() * glm::vec3(inDims) / glm::vec3(outDims);
    Volume copy(outDims, spacing, volume.type());
    if (volume.type() == VoxelType::UInt8) {
        boxFilter(volume.voxels8(), inDims, factors, copy.voxels8(), outDims, progress);
    } else {
        boxFilter(volume.voxels16(), inDims, factors, copy.voxels16(), outDims, progress);
    }
    copy.updateValueRange();
    copy.setUnits(volume.units());
    if (volume.patient()) {
        // The copy spans the same box: its first voxel centre is half a new voxel in from the
        // box's corner, which lies half an old voxel before the old first centre.
        PatientPlacement placement = *volume.patient();
        const glm::dvec3 shift = 0.5 * (glm::dvec3(spacing) - glm::dvec3(volume.spacing()));
        placement.origin += placement.axes * shift;
        copy.setPatient(placement);
    }
    return copy;
}

std::string formatFactors(glm::ivec3 factors) {
    if (factors.x == factors.y && factors.y == factors.z) {
        return std::to_string(factors.x) + "x";
    }
    return formatDims(factors);
}

std::string formatDims(glm::ivec3 dims) {
    return std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z);
}

}  // namespace voxscope::core
