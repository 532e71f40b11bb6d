#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/base/shader_constants.h"
#include "core/cpu/fast/fast_tables.h"
#include "core/scene/render_settings.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/trilinear_sampler.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume_geometry.h"

// The fast caster's gradient sources and shading, each the reference's (cpu_ray_marcher.cpp)
// function for function: inline, since every shaded sample calls them.
namespace voxscope::core::fast {

// Decoded precomputed gradients are in fractions of the volume's value range: this makes them
// fractions of the domain, as the reference's are.
inline float precomputedGradientScale(const GradientVolume& gradients, ValueDomain domain) {
    return gradients.valueRange() / (domain.high - domain.low);
}

// Central differences of h voxels along each axis, divided by the distance between the two
// samples in voxels of the smallest spacing and by the domain's width.
inline glm::vec3 centralDifferenceScale(const RenderSettings& settings,
                                        const VolumeGeometry& geometry, ValueDomain domain) {
    glm::vec3 scale;
    for (int axis = 0; axis < 3; ++axis) {
        scale[axis] = 1.0f / (2.0f * settings.gradientStepVoxels *
                              geometry.spacingInMinSpacings[axis] * (domain.high - domain.low));
    }
    return scale;
}

// The precomputed gradient texels, filtered and decoded as the reference's gradientAt does.
class PrecomputedGradient {
public:
    PrecomputedGradient(const GradientVolume& gradients, ValueDomain domain)
        : m_sampler(gradients.texels().data(), gradients.dims()),
          m_texels(gradients.texels().data()),
          m_scale(precomputedGradientScale(gradients, domain)) {}

    glm::vec3 operator()(glm::vec3 voxel) const {
        const glm::vec4 texel =
            m_sampler.interpolate<glm::vec4>(
                voxel, [this](std::ptrdiff_t index) { return glm::vec4(m_texels[index]); }) *
            (1.0f / 255.0f);
        return decodeGradient(texel) * m_scale;
    }

private:
    TrilinearSampler<glm::u8vec4> m_sampler;
    const glm::u8vec4* m_texels;
    float m_scale;  // fractions of the volume's value range to fractions of the domain
};

// Central differences of h voxels per axis on the fly, as the reference's gradientAt.
template <class T>
class OnTheFlyGradient {
public:
    OnTheFlyGradient(const TrilinearSampler<T>& sampler, const RenderSettings& settings,
                     const VolumeGeometry& geometry, ValueDomain domain)
        : m_sampler(sampler),
          m_h(settings.gradientStepVoxels),
          m_scale(centralDifferenceScale(settings, geometry, domain)) {}

    glm::vec3 operator()(glm::vec3 voxel) const {
        glm::vec3 gradient;
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec3 offset(0.0f);
            offset[axis] = m_h;
            gradient[axis] = (m_sampler.sample(voxel + offset) - m_sampler.sample(voxel - offset)) *
                             m_scale[axis];
        }
        return gradient;
    }

private:
    const TrilinearSampler<T>& m_sampler;
    float m_h;
    glm::vec3 m_scale;
};

// The reference's shade: two-sided Phong with a headlight along -direction.
inline glm::vec3 shade(const PhongMaterial& phong, const SpecularPower& power, glm::vec3 colour,
                       glm::vec3 gradient, glm::vec3 toLight) {
    const float length = glm::length(gradient);
    if (length < shader::kMinGradientLength) {
        return colour;  // no surface direction here: unshaded
    }
    const float cosine = std::abs(glm::dot(gradient, toLight)) / length;
    const float highlight = power(std::max(2.0f * cosine * cosine - 1.0f, 0.0f));
    const glm::vec3 lit =
        colour * (phong.ambient + phong.diffuse * cosine) + glm::vec3(phong.specular * highlight);
    return glm::min(lit, glm::vec3(1.0f));
}

}  // namespace voxscope::core::fast
