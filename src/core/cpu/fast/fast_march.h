#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_bricks.h"
#include "core/cpu/fast/fast_simd.h"
#include "core/cpu/fast/fast_skip_tables.h"
#include "core/cpu/fast/fast_tables.h"
#include "core/cpu/ray_steps.h"
#include "core/scene/volume_cut.h"
#include "core/volume/trilinear_sampler.h"
#include "core/volume/volume_geometry.h"

namespace voxscope::core {

/// Everything the fast caster's rays share for one frame: the tables, the brick walk and the
/// gradient source. Built once per frame, read by every thread.
class FastMarch {
public:
    /// `scene.gradients` must be set when the settings read precomputed gradients.
    FastMarch(const VolumeScene& scene, const RenderSettings& settings);

    /// The volume's premultiplied colour and opacity along the ray (the reference's marchDvr,
    /// marchMip, marchProjection or marchIso). `direction` is the ray's unit direction in local
    /// space, for the headlight.
    glm::vec4 march(const VoxelRay& ray, glm::vec3 direction) const;

    const VolumeGeometry& geometry() const { return m_geometry; }

    /// DVR with bricks: the local box outside which every sample is transparent (a box with
    /// low above high where all are); other modes and no bricks: none.
    const std::optional<LocalBox>& occupiedBox() const { return m_occupiedBox; }

private:
    template <class T>
    glm::vec4 marchMip(const VoxelRay& ray) const;
    template <class T>
    glm::vec4 marchProjection(const VoxelRay& ray) const;
    template <class T, class Gradient>
    glm::vec4 marchDvr(const VoxelRay& ray, glm::vec3 direction, const Gradient& gradient) const;
    template <class Composite>
    glm::vec4 walkFrontToBack(const VoxelRay& ray, Composite composite) const;
    void compositeLanes(const VoxelRay& ray, const simd::Shading* shading, int k, int end,
                        FrontToBack& accumulated) const;
    template <class T>
    float runMaximum(const VoxelRay& ray, const TrilinearSampler<T>& sampler, int k, int end,
                     float maximum, float enough) const;
    template <class T>
    glm::vec4 marchShaded(const VoxelRay& ray, glm::vec3 direction) const;
    template <class T, class Gradient>
    glm::vec4 marchIso(const VoxelRay& ray, glm::vec3 direction, const Gradient& gradient) const;
    template <class T>
    std::optional<float> isoCrossing(const VoxelRay& ray, const TrilinearSampler<T>& sampler) const;
    template <class T>
    const T* voxels() const {
        if constexpr (sizeof(T) == 1) {
            return m_volume.voxels8().data();
        } else {
            return m_volume.voxels16().data();
        }
    }

    const Volume& m_volume;
    const TransferFunction& m_function;
    ValueDomain m_domain;
    RenderSettings m_settings;
    VolumeGeometry m_geometry;
    StepTransferTable m_table;
    SpecularPower m_specular;
    const GradientVolume* m_gradients;         // null: central differences on the fly
    std::optional<BrickWalk> m_bricks;         // empty: no leaps
    std::shared_ptr<const SkipTables> m_skip;  // with m_bricks: the leaps' distances
    std::optional<LocalBox> m_occupiedBox;
    float m_mipTransparentUpTo;  // -1: no value classifies to opacity 0
    float m_isoValue;            // raw units (isoStoredValue)
    bool m_lanes;                // whether the SIMD lanes can address every voxel and texel
    simd::Voxels m_laneVoxels;   // the volume and table as the lanes read them
    simd::Table m_laneTable;
    simd::Shading m_laneShading;  // its toLight set per ray
    // DVR with gradient opacity takes the scalar path (the lanes have no gradient-opacity
    // factor): the position in the factor table is the gradient's length times this.
    bool m_gradientOpacity;
    float m_gradientOpacityEntries;
};

}  // namespace voxscope::core
