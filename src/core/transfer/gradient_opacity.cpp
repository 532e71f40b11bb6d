#include "core/transfer/gradient_opacity.h"

#include <algorithm>
#include <cmath>

#include "core/base/check.h"
#include "core/base/shader_constants.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/volume.h"
#include "core/volume/volume_geometry.h"

namespace voxscope::core {

namespace {

static_assert(GradientOpacity::kEntryCount == shader::kGradientOpacityEntryCount,
              "the shader's table of factors has the model's entries");
constexpr float kLastEntry = float(GradientOpacity::kEntryCount - 1);

// VTK's vtkPiecewiseFunction evaluation: linear between sorted points, the end values outside.
double piecewiseLinear(const std::vector<glm::dvec2>& sorted, double x) {
    if (x <= sorted.front().x) {
        return sorted.front().y;
    }
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        if (x <= sorted[i].x) {
            const glm::dvec2 a = sorted[i - 1], b = sorted[i];
            return b.x > a.x ? a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y) : b.y;
        }
    }
    return sorted.back().y;
}

}  // namespace

GradientOpacity::GradientOpacity() { m_factors.fill(1.0f); }

GradientOpacity::GradientOpacity(bool enabled, float maxMagnitude, const Factors& factors)
    : m_enabled(enabled), m_maxMagnitude(maxMagnitude) {
    VOXSCOPE_CHECK(maxMagnitude > 0.0f && std::isfinite(maxMagnitude));
    for (std::size_t i = 0; i < factors.size(); ++i) {
        m_factors[i] = std::clamp(factors[i], 0.0f, 1.0f);
    }
}

GradientOpacity GradientOpacity::fromPoints(std::vector<glm::dvec2> points) {
    GradientOpacity function;
    function.m_enabled = true;
    if (points.empty()) {
        return function;
    }
    std::stable_sort(points.begin(), points.end(),
                     [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x; });
    if (points.back().x > 0.0) {
        function.m_maxMagnitude = float(points.back().x);
    }
    for (int i = 0; i < kEntryCount; ++i) {
        const double y = piecewiseLinear(points, function.entryMagnitude(i));
        function.m_factors[std::size_t(i)] = std::clamp(float(y), 0.0f, 1.0f);
    }
    return function;
}

GradientOpacity GradientOpacity::boundaryRamp(float maxMagnitude) {
    const double top = maxMagnitude > 0.0f ? maxMagnitude : kDefaultMaxMagnitude;
    return fromPoints({{0.0, 0.0}, {top / 4.0, 1.0}, {top, 1.0}});
}

float GradientOpacity::entryMagnitude(int index) const {
    return float(index) / kLastEntry * m_maxMagnitude;
}

bool GradientOpacity::changesOpacity() const {
    return m_enabled &&
           std::any_of(m_factors.begin(), m_factors.end(), [](float f) { return f < 1.0f; });
}

float GradientOpacity::factor(float magnitude) const {
    if (!m_enabled) {
        return 1.0f;
    }
    return factorAtEntry(magnitude / m_maxMagnitude * kLastEntry);
}

float GradientOpacity::factorAtEntry(float position) const {
    const float clamped = std::clamp(position, 0.0f, kLastEntry);
    const int low = std::min(int(clamped), kEntryCount - 2);
    const float f = clamped - float(low);
    const float a = m_factors[std::size_t(low)];
    const float b = m_factors[std::size_t(low) + 1];
    return a + f * (b - a);
}

void GradientOpacity::drawLine(int fromEntry, float fromFactor, int toEntry, float toFactor) {
    if (fromEntry > toEntry) {
        std::swap(fromEntry, toEntry);
        std::swap(fromFactor, toFactor);
    }
    const int first = std::clamp(fromEntry, 0, kEntryCount - 1);
    const int last = std::clamp(toEntry, 0, kEntryCount - 1);
    for (int i = first; i <= last; ++i) {
        const float t =
            toEntry == fromEntry ? 1.0f : float(i - fromEntry) / float(toEntry - fromEntry);
        m_factors[std::size_t(i)] = std::clamp(std::lerp(fromFactor, toFactor, t), 0.0f, 1.0f);
    }
}

float dataGradientPerRendererGradient(ValueDomain domain, double unitsScale, float minSpacingMm) {
    return float(double(domain.high - domain.low) * std::abs(unitsScale) / double(minSpacingMm));
}

float dataGradientPerRendererGradient(const Volume& volume, ValueDomain domain) {
    return dataGradientPerRendererGradient(domain, volume.units().scale,
                                           VolumeGeometry(volume).minSpacing);
}

namespace {

// Data units per mm of a texel's encoded length: decodeGradient's length is (a / 255)^2 of the
// volume's value range per voxel of the smallest spacing.
float dataPerEncodedLength(const GradientVolume& gradients, const Volume& volume) {
    return float(double(gradients.valueRange()) * std::abs(volume.units().scale) /
                 double(VolumeGeometry(volume).minSpacing));
}

float encodedLength(glm::u8vec4 texel) {
    const float a = float(texel.a) / 255.0f;
    return a * a;
}

}  // namespace

float largestGradientMagnitude(const GradientVolume& gradients, const Volume& volume) {
    std::uint8_t largest = 0;
    for (const glm::u8vec4& texel : gradients.texels()) {
        largest = std::max(largest, texel.a);
    }
    return encodedLength({0, 0, 0, largest}) * dataPerEncodedLength(gradients, volume);
}

std::vector<double> gradientMagnitudeHistogram(const GradientVolume& gradients,
                                               const Volume& volume, float maxMagnitude, int bins,
                                               std::size_t stride) {
    std::array<std::uint64_t, 256> levels{};  // voxels per encoded length byte
    const std::vector<glm::u8vec4>& texels = gradients.texels();
    for (std::size_t i = 0; i < texels.size(); i += std::max<std::size_t>(stride, 1)) {
        ++levels[texels[i].a];
    }
    // Byte a stands for the lengths that round to it, ((a - 1/2) / 255)^2 to ((a + 1/2) / 255)^2:
    // its voxels are spread evenly over the bins of that interval, or the large magnitudes,
    // where the square-root encoding's levels lie several bins apart, would show as a comb.
    std::vector<double> counts(std::size_t(std::max(bins, 1)), 0.0);
    const double binsPerLength =
        double(counts.size()) / maxMagnitude * dataPerEncodedLength(gradients, volume);
    for (int a = 0; a < 256; ++a) {
        if (levels[std::size_t(a)] == 0) {
            continue;
        }
        const double low = std::pow(std::max(a - 0.5, 0.0) / 255.0, 2.0) * binsPerLength;
        const double high = std::pow((a + 0.5) / 255.0, 2.0) * binsPerLength;
        const double perBin = double(levels[std::size_t(a)]) / (high - low);
        for (int bin = int(low); bin < int(counts.size()) && double(bin) < high; ++bin) {
            const double overlap = std::min(high, bin + 1.0) - std::max(low, double(bin));
            counts[std::size_t(bin)] += perBin * overlap;
        }
    }
    return counts;
}

float gradientOpacityEntriesPerRendererGradient(const GradientOpacity& function,
                                                float dataPerRendererGradient) {
    return dataPerRendererGradient / function.maxMagnitude() * kLastEntry;
}

}  // namespace voxscope::core
