// The fast caster's SIMD lanes against the scalar samplers they replace: the same values bit for
// bit (every instruction set rounds as the scalar path does), at the borders too, and Phong
// shading worked by hand on a ramp whose gradient is known.
#include "core/cpu/fast/fast_simd.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <glm/geometric.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/cpu/fast/fast_tables.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/trilinear_sampler.h"
#include "core/volume/volume.h"

namespace voxscope::core {
namespace {

// Odd sizes, so that no lane count divides a row, filled with random values.
Volume randomVolume(VoxelType type, std::uint32_t seed) {
    Volume volume({13, 11, 9}, glm::vec3(1.0f), type);
    std::mt19937 random(seed);
    if (type == VoxelType::UInt8) {
        for (std::uint8_t& voxel : volume.voxels8()) {
            voxel = std::uint8_t(random() % 256);
        }
    } else {
        for (std::uint16_t& voxel : volume.voxels16()) {
            voxel = std::uint16_t(random() % 65536);
        }
    }
    volume.updateValueRange();
    return volume;
}

simd::Voxels lanesOf(const Volume& volume) {
    return {reinterpret_cast<const std::uint8_t*>(volume.bytes().data()),
            bytesPerVoxel(volume.type()), volume.dims()};
}

// Rays from outside the volume through it and out again: the border clamps on both sides.
std::vector<VoxelRay> raysThrough(glm::ivec3 dims, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<VoxelRay> rays;
    for (int i = 0; i < 40; ++i) {
        const glm::vec3 from =
            glm::vec3(unit(random), unit(random), unit(random)) * (glm::vec3(dims) + 3.0f) - 2.0f;
        const glm::vec3 to =
            glm::vec3(unit(random), unit(random), unit(random)) * (glm::vec3(dims) + 3.0f) - 2.0f;
        const int count = 1 + i % 37;  // runs shorter and longer than the lanes
        const glm::vec3 step = (to - from) / float(count);
        rays.push_back({from, step, 1.0f / step, count});
    }
    return rays;
}

template <class T>
void expectValuesAsTheScalarSampler(const Volume& volume, const T* voxels) {
    const TrilinearSampler<T> sampler(voxels, volume.dims());
    for (const VoxelRay& ray : raysThrough(volume.dims(), 7)) {
        for (int first = 0; first < ray.count; first += simd::kMaxSamples) {
            const int count = std::min(ray.count - first, simd::kMaxSamples);
            float values[simd::kMaxSamples];
            simd::sampleValues(lanesOf(volume), ray, first, count, values);
            float largest = -1.0f;
            for (int i = 0; i < count; ++i) {
                const glm::vec3 voxel = ray.start + float(first + i) * ray.step;
                ASSERT_EQ(values[i], sampler.sample(voxel))
                    << "sample " << first + i << " at " << voxel.x << ", " << voxel.y << ", "
                    << voxel.z;
                largest = std::max(largest, values[i]);
            }
            ASSERT_EQ(simd::maximumOfSamples(lanesOf(volume), ray, first, count), largest);
        }
    }
}

// Each value, and the largest of a run (the MIP's), lanes past the run's end left out.
TEST(FastSimd, SampleValuesAreTheScalarSamplersFor8And16BitVoxels) {
    const Volume bytes = randomVolume(VoxelType::UInt8, 1);
    expectValuesAsTheScalarSampler(bytes, bytes.voxels8().data());
    const Volume shorts = randomVolume(VoxelType::UInt16, 2);
    expectValuesAsTheScalarSampler(shorts, shorts.voxels16().data());
}

// A function with structure in every channel, so that a wrong node or weight shows.
TransferFunction rainbow() {
    TransferFunction function;
    for (int entry = 0; entry < kTransferEntryCount; ++entry) {
        const float x = float(entry) / float(kTransferEntryCount - 1);
        function.setEntry(
            entry, {x, 1.0f - x, 0.5f + 0.5f * std::sin(20.0f * x), entry < 40 ? 0.0f : x * x});
    }
    return function;
}

TEST(FastSimd, ClassifiedSamplesAreTheScalarTablesWithTransparentOnesZero) {
    for (const VoxelType type : {VoxelType::UInt8, VoxelType::UInt16}) {
        const Volume volume = randomVolume(type, 3);
        const ValueDomain domain =
            type == VoxelType::UInt8 ? ValueDomain{0.0f, 255.0f} : ValueDomain{100.0f, 60000.0f};
        const StepTransferTable table(rainbow(), domain, 0.5f);
        const auto scalarSample = [&](glm::vec3 voxel) {
            if (type == VoxelType::UInt8) {
                return TrilinearSampler<std::uint8_t>(volume.voxels8().data(), volume.dims())
                    .sample(voxel);
            }
            return TrilinearSampler<std::uint16_t>(volume.voxels16().data(), volume.dims())
                .sample(voxel);
        };
        int transparent = 0;
        for (const VoxelRay& ray : raysThrough(volume.dims(), 11)) {
            const int count = std::min(ray.count, simd::kMaxSamples);
            simd::Samples samples;
            const bool anyVisible = simd::classifySamples(lanesOf(volume), table.lanes(), nullptr,
                                                          ray, 0, count, samples);
            bool visible = false;
            for (int i = 0; i < count; ++i) {
                glm::vec4 expected = table.classify(scalarSample(ray.start + float(i) * ray.step));
                if (expected.a <= 0.0f) {
                    expected = glm::vec4(0.0f);
                    ++transparent;
                } else {
                    visible = true;
                }
                ASSERT_EQ(glm::vec4(samples.r[i], samples.g[i], samples.b[i], samples.a[i]),
                          expected)
                    << "sample " << i;
            }
            EXPECT_EQ(anyVisible, visible);
        }
        EXPECT_GT(transparent, 0) << "the test should cover transparent samples";
    }
}

// Along x the voxels rise by 20 a voxel: the gradient is (20, 0, 0) per voxel inside, so with
// the light along +x the cosine is 1 and the highlight full: lit = colour (ambient + diffuse) +
// specular, clamped at 1. With the light along y the cosine and highlight are 0: colour x ambient.
Volume rampAlongX() {
    Volume volume({12, 6, 6}, glm::vec3(1.0f), VoxelType::UInt8);
    for (int z = 0; z < 6; ++z) {
        for (int y = 0; y < 6; ++y) {
            for (int x = 0; x < 12; ++x) {
                volume.voxels8()[std::size_t(x + 12 * (y + 6 * z))] = std::uint8_t(20 * x);
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

simd::Shading phong(glm::vec3 toLight) {
    simd::Shading shading{};
    shading.differenceScale = glm::vec3(1.0f / (2.0f * 1.0f * 255.0f));
    shading.differenceStep = 1.0f;
    shading.ambient = 0.1f;
    shading.diffuse = 0.7f;
    shading.specular = 0.2f;
    shading.shininess = 10.0f;
    shading.wholeShininess = 10;
    shading.minGradientLength = 1e-3f;
    shading.toLight = toLight;
    return shading;
}

TEST(FastSimd, CentralDifferenceShadingOnARampIsPhongByHand) {
    const Volume volume = rampAlongX();
    const glm::vec4 colour(0.5f, 0.25f, 1.0f, 1.0f);
    TransferFunction function;
    for (int entry = 0; entry < kTransferEntryCount; ++entry) {
        function.setEntry(entry, colour);
    }
    const StepTransferTable table(function, {0.0f, 255.0f}, 1.0f);
    // Samples at x = 2 .. 9, inside, so that x +- 1 reads no clamped voxel.
    const VoxelRay ray{{2.0f, 2.5f, 3.0f}, {1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 8};
    const struct {
        glm::vec3 toLight;
        glm::vec3 lit;
    } cases[] = {
        {{1.0f, 0.0f, 0.0f}, glm::min(glm::vec3(colour) * 0.8f + 0.2f, glm::vec3(1.0f))},
        {{-1.0f, 0.0f, 0.0f}, glm::min(glm::vec3(colour) * 0.8f + 0.2f, glm::vec3(1.0f))},
        {{0.0f, 1.0f, 0.0f}, glm::vec3(colour) * 0.1f},
    };
    for (const auto& c : cases) {
        const simd::Shading shading = phong(c.toLight);
        simd::Samples samples;
        simd::classifySamples(lanesOf(volume), table.lanes(), &shading, ray, 0, ray.count, samples);
        for (int i = 0; i < ray.count; ++i) {
            EXPECT_NEAR(samples.r[i], c.lit.r, 1e-6f) << "sample " << i;
            EXPECT_NEAR(samples.g[i], c.lit.g, 1e-6f) << "sample " << i;
            EXPECT_NEAR(samples.b[i], c.lit.b, 1e-6f) << "sample " << i;
            EXPECT_FLOAT_EQ(samples.a[i], 1.0f);
        }
    }
}

TEST(FastSimd, ShadingWithoutAGradientLeavesTheColour) {
    Volume flat({8, 8, 8}, glm::vec3(1.0f), VoxelType::UInt8);
    for (std::uint8_t& voxel : flat.voxels8()) {
        voxel = 90;
    }
    flat.updateValueRange();
    TransferFunction function;
    for (int entry = 0; entry < kTransferEntryCount; ++entry) {
        function.setEntry(entry, {0.3f, 0.6f, 0.9f, 0.5f});
    }
    const StepTransferTable table(function, {0.0f, 255.0f}, 1.0f);
    const simd::Shading shading = phong({0.0f, 0.0f, 1.0f});
    const VoxelRay ray{{-1.0f, 3.0f, 3.0f}, {0.7f, 0.1f, 0.0f}, {1.0f / 0.7f, 10.0f, 0.0f}, 14};
    simd::Samples samples;
    simd::classifySamples(lanesOf(flat), table.lanes(), &shading, ray, 0, ray.count, samples);
    for (int i = 0; i < ray.count; ++i) {
        EXPECT_EQ(glm::vec3(samples.r[i], samples.g[i], samples.b[i]),
                  glm::vec3(table.classify(90.0f)))
            << "sample " << i;
    }
}

// The precomputed gradients of the same ramp, filtered in the lanes: the same lit colour. The
// texels hold the direction to 8 bits: y and z decode to within 1/255 of 0, which tilts the
// normal by under 0.4 degrees and dims the highlight by under 1e-3 (0.2 (1 - 6e-5)^10).
TEST(FastSimd, PrecomputedGradientShadingOnARampIsPhongByHand) {
    const Volume volume = rampAlongX();
    const GradientVolume gradients(volume);
    TransferFunction function;
    for (int entry = 0; entry < kTransferEntryCount; ++entry) {
        function.setEntry(entry, {0.5f, 0.25f, 1.0f, 1.0f});
    }
    const StepTransferTable table(function, {0.0f, 220.0f}, 1.0f);
    simd::Shading shading = phong({1.0f, 0.0f, 0.0f});
    shading.gradientTexels = &gradients.texels().front().r;
    shading.gradientScale = gradients.valueRange() / 220.0f;
    const VoxelRay ray{{2.0f, 2.5f, 3.0f}, {1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 8};
    simd::Samples samples;
    simd::classifySamples(lanesOf(volume), table.lanes(), &shading, ray, 0, ray.count, samples);
    for (int i = 0; i < ray.count; ++i) {
        EXPECT_NEAR(samples.r[i], 0.5f * 0.8f + 0.2f, 1e-3f) << "sample " << i;
        EXPECT_NEAR(samples.g[i], 0.25f * 0.8f + 0.2f, 1e-3f) << "sample " << i;
        EXPECT_NEAR(samples.b[i], 1.0f, 1e-3f) << "sample " << i;
    }
}

}  // namespace
}  // namespace voxscope::core
