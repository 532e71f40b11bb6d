#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "core/volume/value_domain.h"

namespace voxscope::core {

class GradientVolume;
class Volume;

/// Gradient opacity (VTK's and 3D Slicer's): a factor in [0, 1] by which DVR multiplies each
/// sample's opacity (per voxel, before the step correction, so the picture stays independent of
/// the step), as a function of the gradient magnitude |grad v| at the sample in DATA UNITS PER
/// MILLIMETRE: the volume's values after its rescale (Hounsfield units for CT), per mm of
/// physical distance (the voxel spacing). This is what a Slicer preset's gradientOpacity x
/// means for a volume with a spacing. Low factors at small magnitudes hide the insides of
/// homogeneous regions and so emphasise boundaries.
///
/// A table of kEntryCount factors over [0, maxMagnitude]: entry i sits at
/// i / (kEntryCount - 1) * maxMagnitude, linear between entries, the end entries beyond them.
/// Disabled (the default) means a factor of 1 everywhere: the renderers then take no gradients
/// for it and draw exactly what they drew without it. No Qt, no GL.
class GradientOpacity {
public:
    static constexpr int kEntryCount = 256;
    using Factors = std::array<float, kEntryCount>;
    /// The span of a function made without a volume or a preset's points: 100 data units per
    /// mm, a soft-tissue-to-bone edge of CT at 1 mm voxels is several hundred.
    static constexpr float kDefaultMaxMagnitude = 100.0f;

    /// Disabled, every factor 1, over [0, kDefaultMaxMagnitude].
    GradientOpacity();
    /// As stored (a scene file): factors clamped to [0, 1]; maxMagnitude must be positive and
    /// finite (the readers check it).
    GradientOpacity(bool enabled, float maxMagnitude, const Factors& factors);

    /// A piecewise-linear function through points (x: magnitude, data units per mm; y: factor),
    /// clamped to the end values outside them, as a VTK piecewise function is. The table spans
    /// [0, the largest x] (kDefaultMaxMagnitude where that is not positive), so the whole
    /// function lies on it and what lies beyond is the last point's value; points need not be
    /// sorted. Enabled. Factors are clamped to [0, 1]; an empty list gives factor 1.
    static GradientOpacity fromPoints(std::vector<glm::dvec2> points);
    /// Enabled, a ramp from 0 at magnitude 0 to 1 at maxMagnitude / 4, 1 beyond: the insides of
    /// homogeneous regions fade, their boundaries stay (the editor's first function).
    static GradientOpacity boundaryRamp(float maxMagnitude);

    bool enabled() const { return m_enabled; }
    void setEnabled(bool enabled) { m_enabled = enabled; }
    /// Enabled with some factor below 1. Most of Slicer's presets carry "4 0 1 255 1", a
    /// factor of 1 everywhere: the renderers skip such a function, which changes no opacity,
    /// instead of taking their slower gradient-opacity path (the fast caster's scalar one).
    bool changesOpacity() const;
    /// The magnitude of the last entry, data units per mm (> 0).
    float maxMagnitude() const { return m_maxMagnitude; }
    const Factors& factors() const { return m_factors; }
    /// The magnitude entry i stands for, data units per mm.
    float entryMagnitude(int index) const;

    /// The factor at a magnitude (data units per mm): linear between entries, clamped at the
    /// ends. 1 when disabled.
    float factor(float magnitude) const;
    /// The factor at a continuous entry position in [0, kEntryCount - 1] (clamped): what the
    /// renderers look up after turning their gradient length into a position.
    float factorAtEntry(float position) const;

    /// Sets every entry from fromEntry to toEntry (inclusive, either order) on the straight line
    /// between the two factors (clamped to [0, 1]): a freehand stroke with no gaps.
    void drawLine(int fromEntry, float fromFactor, int toEntry, float toFactor);

    bool operator==(const GradientOpacity&) const = default;

private:
    bool m_enabled = false;
    float m_maxMagnitude = kDefaultMaxMagnitude;
    Factors m_factors;
};

/// Data units per mm of one unit of the renderers' gradient length: the ray marchers measure
/// gradients in fractions of the transfer function's value domain per voxel of the smallest
/// spacing (ray_march.glsl's gradientAt), so |grad v| = length * (domain span in stored units) *
/// (data units per stored unit) / (smallest spacing in mm). The per-axis spacing is already in
/// the renderers' differences, so this one number is right for anisotropic voxels too.
float dataGradientPerRendererGradient(ValueDomain domain, double unitsScale, float minSpacingMm);
/// The same for a volume: its DataUnits' scale and its smallest spacing.
float dataGradientPerRendererGradient(const Volume& volume, ValueDomain domain);

/// The gradient magnitudes of a volume's precomputed gradients (at the voxels, h = 1 voxel), in
/// data units per mm: the largest, and a histogram of `bins` equal bins over [0, maxMagnitude]
/// (larger ones left out), for the editor's backdrop. Every `stride`-th voxel is counted; each
/// is spread over the magnitudes its 8-bit encoding stands for, so counts are fractional.
float largestGradientMagnitude(const GradientVolume& gradients, const Volume& volume);
std::vector<double> gradientMagnitudeHistogram(const GradientVolume& gradients,
                                               const Volume& volume, float maxMagnitude, int bins,
                                               std::size_t stride = 1);

/// The renderers' lookup scale: entry position = renderer gradient length * this (then clamped
/// to the table), so one multiply turns the gradient into the table's position per sample.
float gradientOpacityEntriesPerRendererGradient(const GradientOpacity& function,
                                                float dataPerRendererGradient);

}  // namespace voxscope::core
