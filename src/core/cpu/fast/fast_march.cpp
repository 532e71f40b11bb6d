#include "core/cpu/fast/fast_march.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <limits>

#include "core/base/shader_constants.h"
#include "core/cpu/fast/fast_gradients.h"
#include "core/cpu/ray_steps.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/trilinear_sampler.h"

namespace voxscope::core {

namespace {

using fast::centralDifferenceScale;
using fast::OnTheFlyGradient;
using fast::PrecomputedGradient;
using fast::precomputedGradientScale;
using fast::shade;
using shader::kMinGradientLength;

// Samples a DVR ray takes after one brick test: one call of the lanes.
constexpr int kRunSamples = simd::kMaxSamples;

// The largest raw value v, if any, that a MIP may treat as "nothing": every value up to it
// classifies to opacity 0, so a ray whose maximum is at most v shows (0, 0, 0, 0), as the
// reference's premultiplied classify(maximum) does. Found with the reference's own
// entryPosition, which rounds monotonically, so no sample at most v lands past the last
// transparent entry.
float transparentUpTo(const TransferFunction& function, ValueDomain domain) {
    int last = -1;
    while (last + 1 < kTransferEntryCount && function.entry(last + 1).a == 0.0f) {
        ++last;
    }
    if (last < 0) {
        return -1.0f;
    }
    const float guess = std::floor(domain.low + float(last) * (domain.high - domain.low) /
                                                    float(kTransferEntryCount - 1));
    float value = guess + 2.0f;
    while (value >= guess - 2.0f && domain.entryPosition(value) > float(last)) {
        value -= 1.0f;
    }
    return domain.entryPosition(value) <= float(last) ? value : -1.0f;
}

// The lanes address voxels and texels with 32-bit byte offsets.
bool lanesReachEverything(const Volume& volume, const GradientVolume* gradients) {
    constexpr std::uint64_t kReach = std::uint64_t(1) << 31;
    return volume.byteCount() + Volume::kReadPadding < kReach &&
           (!gradients || (gradients->dims() == volume.dims() &&
                           4 * std::uint64_t(gradients->texels().size()) < kReach));
}

// The local box of the occupied bricks (brick b spans voxel coordinates [8b - 0.5, 8b + 7.5)),
// a voxel wider each side for the rounding of sample positions. Low above high where nothing
// is occupied.
LocalBox occupiedLocalBox(const SkipTables& tables, const VolumeGeometry& geometry) {
    if (glm::any(glm::greaterThan(tables.occupiedLow, tables.occupiedHigh))) {
        return {glm::vec3(1.0f), glm::vec3(-1.0f)};
    }
    glm::vec3 low, high;  // voxel coordinates
    for (int axis = 0; axis < 3; ++axis) {
        low[axis] = BrickWalk::boxLow(tables.occupiedLow[axis]) - 1.0f;
        high[axis] = BrickWalk::boxLow(tables.occupiedHigh[axis] + 1) + 1.0f;
    }
    return {geometry.localFromVoxel(low), geometry.localFromVoxel(high)};
}

simd::Voxels laneVoxels(const Volume& volume) {
    return {reinterpret_cast<const std::uint8_t*>(volume.bytes().data()),
            bytesPerVoxel(volume.type()), volume.dims()};
}

simd::Shading laneShading(const RenderSettings& settings, const VolumeGeometry& geometry,
                          ValueDomain domain, const GradientVolume* gradients,
                          const SpecularPower& power) {
    simd::Shading shading{};
    if (gradients) {
        shading.gradientTexels = &gradients->texels().front().r;
        shading.gradientScale = precomputedGradientScale(*gradients, domain);
    }
    shading.differenceScale = centralDifferenceScale(settings, geometry, domain);
    shading.differenceStep = settings.gradientStepVoxels;
    shading.ambient = settings.phong.ambient;
    shading.diffuse = settings.phong.diffuse;
    shading.specular = settings.phong.specular;
    shading.shininess = power.shininess();
    shading.wholeShininess = power.wholeExponent();
    shading.minGradientLength = kMinGradientLength;
    return shading;
}

}  // namespace

FastMarch::FastMarch(const VolumeScene& scene, const RenderSettings& settings)
    : m_volume(scene.volume),
      m_function(scene.transferFunction),
      m_domain(scene.domain),
      m_settings(settings),
      m_geometry(scene.volume),
      m_table(scene.transferFunction, scene.domain, settings.stepVoxels),
      m_specular(settings.phong.shininess),
      m_gradients(readsPrecomputedGradients(settings) ? scene.gradients : nullptr),
      m_mipTransparentUpTo(transparentUpTo(scene.transferFunction, scene.domain)),
      m_isoValue(isoStoredValue(settings, scene.volume)),
      m_lanes(lanesReachEverything(scene.volume, m_gradients)),
      m_laneVoxels(laneVoxels(scene.volume)),
      m_laneTable(m_table.lanes()),
      m_laneShading(laneShading(settings, m_geometry, scene.domain, m_gradients, m_specular)),
      m_gradientOpacity(appliesGradientOpacity(settings)),
      m_gradientOpacityEntries(gradientOpacityEntriesPerRendererGradient(
          settings.gradientOpacity, dataGradientPerRendererGradient(scene.volume, scene.domain))) {
    if (scene.bricks) {
        m_bricks.emplace(*scene.bricks);
        m_skip = skipTablesFor(*scene.bricks, scene.transferFunction, scene.domain,
                               settings.stepVoxels, m_laneTable);
        m_laneVoxels.visibleCellBlocks = m_skip->visibleCellBlocks.data();
        if (settings.mode == RenderMode::DirectVolumeRendering) {
            m_occupiedBox = occupiedLocalBox(*m_skip, m_geometry);
        }
        m_laneVoxels.cellBlockCount = scene.bricks->cellBlockCount();
    }
}

glm::vec4 FastMarch::march(const VoxelRay& ray, glm::vec3 direction) const {
    const bool bytes = m_volume.type() == VoxelType::UInt8;
    switch (m_settings.mode) {
        case RenderMode::DirectVolumeRendering:
        case RenderMode::Isosurface:
            return bytes ? marchShaded<std::uint8_t>(ray, direction)
                         : marchShaded<std::uint16_t>(ray, direction);
        case RenderMode::MaximumIntensityProjection:
            return bytes ? marchMip<std::uint8_t>(ray) : marchMip<std::uint16_t>(ray);
        case RenderMode::MinimumIntensityProjection:
        case RenderMode::AverageIntensityProjection:
            return bytes ? marchProjection<std::uint8_t>(ray) : marchProjection<std::uint16_t>(ray);
    }
    return glm::vec4(0.0f);
}

// The reference's marchProjection: every sample read, the smallest or the mean classified.
template <class T>
glm::vec4 FastMarch::marchProjection(const VoxelRay& ray) const {
    if (ray.count == 0) {
        return glm::vec4(0.0f);
    }
    const TrilinearSampler<T> sampler(voxels<T>(), m_volume.dims());
    float minimum = 1e30f, sum = 0.0f;
    for (int k = 0; k < ray.count; ++k) {
        const float value = sampler.sample(ray.start + float(k) * ray.step);
        minimum = std::min(minimum, value);
        sum += value;
    }
    const bool minimumWanted = m_settings.mode == RenderMode::MinimumIntensityProjection;
    const glm::vec4 rgba =
        m_function.classify(minimumWanted ? minimum : sum / float(ray.count), m_domain);
    return {glm::vec3(rgba) * rgba.a, rgba.a};
}

// The modes that shade (DVR, the isosurface), with the gradient source the settings ask for.
template <class T>
glm::vec4 FastMarch::marchShaded(const VoxelRay& ray, glm::vec3 direction) const {
    const auto march = [&](const auto& gradient) {
        return m_settings.mode == RenderMode::Isosurface ? marchIso<T>(ray, direction, gradient)
                                                         : marchDvr<T>(ray, direction, gradient);
    };
    const TrilinearSampler<T> sampler(voxels<T>(), m_volume.dims());
    if (m_gradients) {
        return march(PrecomputedGradient(*m_gradients, m_domain));
    }
    return march(OnTheFlyGradient<T>(sampler, m_settings, m_geometry, m_domain));
}

// The reference's isoCrossing in sample units: the position, in samples from the first, of the
// first crossing of the iso value. The brick walk leaps as the reference's does (a brick that
// holds no crossing after testing the step into it) and reads the sample before a brick that
// holds one again.
template <class T>
std::optional<float> FastMarch::isoCrossing(const VoxelRay& ray,
                                            const TrilinearSampler<T>& sampler) const {
    const auto sample = [&](int k) { return sampler.sample(ray.start + float(k) * ray.step); };
    const float iso = m_isoValue;
    bool known = false;  // whether `previous` holds the value of sample k - 1
    float previous = 0.0f;
    const auto crossingBefore = [&](int k, float value) -> std::optional<float> {
        if (known && crossesIso(previous, value, iso)) {
            return float(k - 1) + isoFraction(previous, value, iso);
        }
        return std::nullopt;
    };
    // Samples k up to end, each tested against the one before; k is left at end.
    const auto walk = [&](int& k, int end) -> std::optional<float> {
        for (; k < end; ++k) {
            const float value = sample(k);
            if (const auto at = crossingBefore(k, value)) {
                return at;
            }
            previous = value;
            known = true;
        }
        return std::nullopt;
    };
    int k = 0;
    if (!m_bricks) {
        return walk(k, ray.count);
    }
    BrickCursor cursor(*m_bricks, ray, 0);
    for (; k < ray.count; cursor.advance()) {
        const int end = cursor.end(ray.count);
        if (end <= k) {
            continue;
        }
        if (!brickHoldsIso(m_bricks->grid().range(cursor.brick()), iso)) {
            if (known) {
                if (const auto at = crossingBefore(k, sample(k))) {
                    return at;
                }
                known = false;
            }
            k = end;
            continue;
        }
        if (!known && k > 0) {
            previous = sample(k - 1);
            known = true;
        }
        if (const auto at = walk(k, end)) {
            return at;
        }
    }
    return std::nullopt;
}

// The reference's marchIso: opaque, the iso value's colour, shaded where the ray crosses.
template <class T, class Gradient>
glm::vec4 FastMarch::marchIso(const VoxelRay& ray, glm::vec3 direction,
                              const Gradient& gradient) const {
    const TrilinearSampler<T> sampler(voxels<T>(), m_volume.dims());
    const std::optional<float> at = isoCrossing(ray, sampler);
    if (!at) {
        return glm::vec4(0.0f);
    }
    glm::vec3 colour(m_function.classify(m_isoValue, m_domain));
    if (m_settings.shading) {
        colour = shade(m_settings.phong, m_specular, colour, gradient(ray.start + *at * ray.step),
                       -direction);
    }
    return {colour, 1.0f};
}

// The reference's marchDvr, with the brick test made once per brick: on entering a brick the
// ray either leaps past it and every empty brick around it (BrickGrid::emptyDistance), or
// learns how many samples it may take before testing again.
template <class T, class Gradient>
glm::vec4 FastMarch::marchDvr(const VoxelRay& ray, glm::vec3 direction,
                              const Gradient& gradient) const {
    const TrilinearSampler<T> sampler(voxels<T>(), m_volume.dims());
    const glm::vec3 toLight = -direction;
    const auto sampleColour = [&](glm::vec3 voxel) {
        const float value = sampler.sample(voxel);
        glm::vec4 rgba = m_table.classify(value);
        if (rgba.a <= 0.0f) {
            return glm::vec4(0.0f);
        }
        glm::vec3 g(0.0f);
        if (m_gradientOpacity) {
            // The reference's order: the factor scales the per-voxel opacity, then the step
            // correction (one pow per sample, as the reference pays).
            g = gradient(voxel);
            const float factor =
                m_settings.gradientOpacity.factorAtEntry(glm::length(g) * m_gradientOpacityEntries);
            rgba.a = correctOpacity(m_function.classify(value, m_domain).a * factor,
                                    m_settings.stepVoxels);
            if (rgba.a <= 0.0f) {
                return glm::vec4(0.0f);
            }
        }
        if (m_settings.shading) {
            const glm::vec3 lit = shade(m_settings.phong, m_specular, glm::vec3(rgba),
                                        m_gradientOpacity ? g : gradient(voxel), toLight);
            rgba = glm::vec4(lit, rgba.a);
        }
        return rgba;
    };
    if (m_settings.compositing == Compositing::FrontToBack) {
        if (m_lanes && !m_gradientOpacity) {
            simd::Shading shading = m_laneShading;
            shading.toLight = toLight;
            const simd::Shading* lit = m_settings.shading ? &shading : nullptr;
            return walkFrontToBack(ray, [&](int k, int end, FrontToBack& accumulated) {
                compositeLanes(ray, lit, k, end, accumulated);
            });
        }
        return walkFrontToBack(ray, [&](int k, int end, FrontToBack& accumulated) {
            for (; k < end && !accumulated.opaque(); ++k) {
                accumulated.add(sampleColour(ray.start + float(k) * ray.step));
            }
        });
    }
    glm::vec4 accumulated(0.0f);
    int brickBegin = m_bricks ? ray.count : -1;  // samples after it need no brick test
    for (int k = ray.count - 1; k >= ray.first;) {
        const glm::vec3 voxel = ray.start + float(k) * ray.step;
        if (k <= brickBegin) {
            const glm::ivec3 brick = m_bricks->brickAt(voxel);
            const int empty = m_skip->emptyDistance[m_bricks->index(brick)];
            if (empty > 0) {
                k = m_bricks->previousSampleBefore(ray, brick, k, empty - 1);
                continue;
            }
            brickBegin = m_bricks->previousSampleBefore(ray, brick, k);
        }
        compositeBackToFront(accumulated, sampleColour(voxel));
        --k;
    }
    return accumulated;
}

// Front to back, with the brick test made once per run of samples: the brick of sample k
// either is empty, and the ray leaps past the cube of empty bricks ahead of it in its
// direction (BrickGrid::forwardEmptyDistance), or holds something, and composite(k, end,
// accumulated) takes the next kRunSamples samples, stopping when the ray is opaque. A run may reach
// into the empty bricks after an occupied one; the lanes' test of cell blocks makes those samples
// cheap, cheaper than walking the grid brick by brick to find where the occupied ones end.
template <class Composite>
glm::vec4 FastMarch::walkFrontToBack(const VoxelRay& ray, Composite composite) const {
    FrontToBack accumulated;
    if (!m_bricks) {
        composite(ray.first, ray.count, accumulated);
        return accumulated.premultiplied();
    }
    const std::uint8_t* emptyAhead =
        m_skip->forwardEmptyDistance[std::size_t(BrickGrid::octantOf(ray.step))].data();
    for (int k = ray.first; k < ray.count && !accumulated.opaque();) {
        const glm::ivec3 brick = m_bricks->brickAt(ray.start + float(k) * ray.step);
        const int empty = emptyAhead[m_bricks->index(brick)];
        if (empty > 0) {
            // Out of the cube of empty bricks ahead, then on from there: nextSampleAfter's
            // walls with a radius are the cube's far walls whichever way the ray goes.
            k = m_bricks->nextSampleAfter(ray, brick, k, empty - 1);
            continue;
        }
        const int end = std::min(k + kRunSamples, ray.count);
        composite(k, end, accumulated);
        k = end;
    }
    return accumulated.premultiplied();
}

// Samples k .. end - 1 classified in lanes and composited front to back until the ray is
// opaque (up to kMaxSamples - 1 samples past that point are classified and not used).
void FastMarch::compositeLanes(const VoxelRay& ray, const simd::Shading* shading, int k, int end,
                               FrontToBack& accumulated) const {
    // A local copy: through the reference, which might alias the samples, the compiler would
    // store and reload the sum at every sample (a fifth of the frame time).
    FrontToBack sum = accumulated;
    simd::Samples samples;
    while (k < end && !sum.opaque()) {
        const int count = std::min(end - k, simd::kMaxSamples);
        if (!simd::classifySamples(m_laneVoxels, m_laneTable, shading, ray, k, count, samples)) {
            k += count;  // transparent samples leave the sum as it is
            continue;
        }
        for (int i = 0; i < count && !sum.opaque(); ++i) {
            sum.add({samples.r[i], samples.g[i], samples.b[i], samples.a[i]});
        }
        k += count;
    }
    accumulated = sum;
}

}  // namespace voxscope::core
