#include "core/volume/volume_slice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <string>

#include "core/base/input_error.h"
#include "core/volume/trilinear_sampler.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

namespace {

constexpr std::array<const char*, 6> kAxisNames{"axial", "coronal", "sagittal", "i", "j", "k"};

// Voxel index to patient mm: origin + axes (spacing * voxel). Raw files and phantoms have no
// patient geometry: their voxel axes stand for L, P, S from the origin.
struct Placement {
    glm::dvec3 origin;
    glm::dmat3 axes;
    glm::dvec3 spacing;

    explicit Placement(const Volume& volume)
        : origin(volume.patient().value_or(PatientPlacement{}).origin),
          axes(volume.patient().value_or(PatientPlacement{}).axes),
          spacing(volume.spacing()) {}

    glm::dvec3 patientAt(glm::dvec3 voxel) const { return origin + axes * (spacing * voxel); }
    glm::dmat3 voxelFromPatient() const {
        return glm::inverse(axes * glm::dmat3(spacing.x, 0, 0, 0, spacing.y, 0, 0, 0, spacing.z));
    }
};

// The plane's unit directions across, down and along the normal, and the pixel sizes across
// and down, before a choice of slice or size.
struct Frame {
    glm::dvec3 across, down, normal;
    double pixelAcross, pixelDown, step;
};

Frame patientFrame(const Placement& placement, SliceAxis axis) {
    Frame frame{};
    switch (axis) {
        case SliceAxis::Axial:  // L to the right, P down: anterior up, patient's right left
            frame = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, 0, 0};
            break;
        case SliceAxis::Coronal:  // L to the right, I down
            frame = {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0, 0, 0};
            break;
        default:  // sagittal: P to the right (anterior on the left), I down
            frame = {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}, 0, 0, 0};
            break;
    }
    const double pixel = std::min({placement.spacing.x, placement.spacing.y, placement.spacing.z});
    frame.pixelAcross = frame.pixelDown = pixel;
    // Slices step by the spacing of the voxel axis nearest to the normal.
    int nearest = 0;
    for (int a = 1; a < 3; ++a) {
        if (std::abs(glm::dot(placement.axes[a], frame.normal)) >
            std::abs(glm::dot(placement.axes[nearest], frame.normal))) {
            nearest = a;
        }
    }
    frame.step = placement.spacing[nearest];
    return frame;
}

Frame voxelFrame(const Placement& placement, SliceAxis axis) {
    // k: i across, j down; j: i across, k down; i: j across, k down.
    const int across = axis == SliceAxis::I ? 1 : 0;
    const int down = axis == SliceAxis::K ? 1 : 2;
    const int normal = axis == SliceAxis::I ? 0 : (axis == SliceAxis::J ? 1 : 2);
    return {placement.axes[across],    placement.axes[down],    placement.axes[normal],
            placement.spacing[across], placement.spacing[down], placement.spacing[normal]};
}

struct Range {
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    void add(double value) {
        low = std::min(low, value);
        high = std::max(high, value);
    }
};

int countOver(const Range& range, double step) {
    return int(std::lround((range.high - range.low) / step)) + 1;
}

[[noreturn]] void refuseChoice(const std::string& what, const std::string& expected, double found) {
    throw InputError("slice " + what + ": expected " + expected + ", found " +
                     std::to_string(found));
}

}  // namespace

const char* sliceAxisName(SliceAxis axis) { return kAxisNames[std::size_t(axis)]; }

std::optional<SliceAxis> sliceAxisNamed(std::string_view name) {
    for (std::size_t i = 0; i < kAxisNames.size(); ++i) {
        if (name == kAxisNames[i]) {
            return SliceAxis(i);
        }
    }
    return std::nullopt;
}

SlicePlane slicePlane(const Volume& volume, SliceAxis axis, const SliceChoice& choice) {
    const Placement placement(volume);
    const bool patientPlane =
        axis == SliceAxis::Axial || axis == SliceAxis::Coronal || axis == SliceAxis::Sagittal;
    const Frame frame = patientPlane ? patientFrame(placement, axis) : voxelFrame(placement, axis);
    // The voxel centres' extent along the three directions.
    Range across, down, along;
    const glm::dvec3 last(volume.dims() - 1);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 voxel(corner & 1 ? last.x : 0.0, corner & 2 ? last.y : 0.0,
                               corner & 4 ? last.z : 0.0);
        const glm::dvec3 at = placement.patientAt(voxel);
        across.add(glm::dot(at, frame.across));
        down.add(glm::dot(at, frame.down));
        along.add(glm::dot(at, frame.normal));
    }
    SlicePlane plane;
    plane.normal = frame.normal;
    plane.step = frame.step;
    plane.count = countOver(along, frame.step);
    const std::string range = "0 to " + std::to_string(plane.count - 1);
    if (choice.index) {
        if (*choice.index < 0 || *choice.index >= plane.count) {
            refuseChoice("index", range, *choice.index);
        }
        plane.index = *choice.index;
        plane.position = along.low + plane.index * frame.step;
    } else if (choice.positionMm) {
        const double half = 0.5 * frame.step;
        if (!(*choice.positionMm >= along.low - half && *choice.positionMm <= along.high + half)) {
            refuseChoice("position",
                         "a position from " + std::to_string(along.low) + " to " +
                             std::to_string(along.high) + " mm",
                         *choice.positionMm);
        }
        plane.position = *choice.positionMm;
        plane.index = std::clamp(int(std::lround((plane.position - along.low) / frame.step)), 0,
                                 plane.count - 1);
    } else {
        plane.index = (plane.count - 1) / 2;
        plane.position = along.low + plane.index * frame.step;
    }
    double firstAcross = across.low, firstDown = down.low;
    double pixelAcross = frame.pixelAcross, pixelDown = frame.pixelDown;
    if (choice.size) {
        plane.width = choice.size->x;
        plane.height = choice.size->y;
        // One pixel size for both directions, the grid's extent (a pixel wider than the
        // centres') fitted into the image and centred.
        const double fit = std::max((across.high - across.low + pixelAcross) / plane.width,
                                    (down.high - down.low + pixelDown) / plane.height);
        pixelAcross = pixelDown = fit;
        firstAcross = 0.5 * (across.low + across.high) - 0.5 * (plane.width - 1) * fit;
        firstDown = 0.5 * (down.low + down.high) - 0.5 * (plane.height - 1) * fit;
    } else {
        plane.width = countOver(across, pixelAcross);
        plane.height = countOver(down, pixelDown);
    }
    plane.column = frame.across * pixelAcross;
    plane.row = frame.down * pixelDown;
    plane.origin =
        frame.across * firstAcross + frame.down * firstDown + frame.normal * plane.position;
    return plane;
}

SlicePlane slicePlaneThrough(const Volume& volume, SliceAxis axis, glm::dvec3 patient) {
    const SlicePlane middle = slicePlane(volume, axis);
    const double first = middle.position - middle.index * middle.step;
    const double along = glm::dot(patient, middle.normal);
    const int index =
        std::clamp(int(std::lround((along - first) / middle.step)), 0, middle.count - 1);
    return slicePlane(volume, axis, {index, {}, {}});
}

SlicePlane slicePlaneAt(const Volume& volume, SliceAxis axis, std::optional<double> positionMm) {
    if (!positionMm) {
        return slicePlane(volume, axis);
    }
    return slicePlaneThrough(volume, axis, slicePlane(volume, axis).normal * *positionMm);
}

glm::dvec3 patientAtVoxel(const Volume& volume, glm::dvec3 voxel) {
    return Placement(volume).patientAt(voxel);
}

glm::dvec3 voxelAtPatient(const Volume& volume, glm::dvec3 patient) {
    const Placement placement(volume);
    return placement.voxelFromPatient() * (patient - placement.origin);
}

glm::dvec3 localAtVoxel(const Volume& volume, glm::dvec3 voxel) {
    // Texture coordinate local / extent + 0.5 spans whole voxels: voxel i's centre is at
    // (i + 0.5) / dims, as both ray marchers sample it.
    const glm::dvec3 extent(volume.normalizedExtent());
    return ((voxel + 0.5) / glm::dvec3(volume.dims()) - 0.5) * extent;
}

glm::dvec3 voxelAtLocal(const Volume& volume, glm::dvec3 local) {
    const glm::dvec3 extent(volume.normalizedExtent());
    return (local / extent + 0.5) * glm::dvec3(volume.dims()) - 0.5;
}

glm::dvec3 patientAtPixel(const SlicePlane& plane, glm::dvec2 pixel) {
    return plane.origin + pixel.x * plane.column + pixel.y * plane.row;
}

glm::dvec2 pixelAtPatient(const SlicePlane& plane, glm::dvec3 patient) {
    // column and row are orthogonal (patient planes: two of L, P, S; voxel planes: two axes
    // of the direction matrix).
    const glm::dvec3 offset = patient - plane.origin;
    return {glm::dot(offset, plane.column) / glm::dot(plane.column, plane.column),
            glm::dot(offset, plane.row) / glm::dot(plane.row, plane.row)};
}

std::vector<float> sampleSlice(const Volume& volume, const SlicePlane& plane) {
    const Placement placement(volume);
    const glm::dmat3 voxelFromPatient = placement.voxelFromPatient();
    const glm::dvec3 limit = glm::dvec3(volume.dims()) - 0.5;
    // A hair of slack, so that a plane through the border voxels' centres (or half a voxel
    // beyond, where the volume ends) is not lost to rounding.
    constexpr double kSlack = 1e-6;
    std::vector<float> values(std::size_t(plane.width) * std::size_t(plane.height));
    volume.visitVoxels([&](auto voxels) {
        const TrilinearSampler sampler(voxels.data(), volume.dims());
        for (int r = 0; r < plane.height; ++r) {
            for (int c = 0; c < plane.width; ++c) {
                const glm::dvec3 at =
                    plane.origin + double(c) * plane.column + double(r) * plane.row;
                const glm::dvec3 voxel = voxelFromPatient * (at - placement.origin);
                const bool inside =
                    glm::all(glm::greaterThanEqual(voxel, glm::dvec3(-0.5 - kSlack))) &&
                    glm::all(glm::lessThanEqual(voxel, limit + kSlack));
                values[std::size_t(r) * std::size_t(plane.width) + std::size_t(c)] =
                    inside ? sampler.sample(glm::vec3(voxel))
                           : std::numeric_limits<float>::quiet_NaN();
            }
        }
    });
    return values;
}

WindowLevel defaultWindowLevel(const Volume& volume) {
    const ValueRange range = volume.valueRange();
    const double low = volume.units().value(range.min);
    const double high = volume.units().value(range.max);
    return {std::max(std::abs(high - low), 1e-6), 0.5 * (low + high)};
}

WindowLevel robustWindowLevel(const Volume& volume, const Histogram& histogram) {
    const std::uint64_t total = histogram.total();
    if (total == 0) {
        return defaultWindowLevel(volume);
    }
    // The first bin whose running count reaches each fraction of the voxels.
    const auto binReaching = [&](double fraction) {
        std::uint64_t running = 0;
        for (std::size_t bin = 0; bin < histogram.counts.size(); ++bin) {
            running += histogram.counts[bin];
            if (double(running) >= fraction * double(total)) {
                return bin;
            }
        }
        return histogram.counts.size() - 1;
    };
    const std::size_t lowBin = binReaching(kRobustLowFraction);
    const std::size_t highBin = binReaching(kRobustHighFraction);
    if (highBin <= lowBin) {
        return defaultWindowLevel(volume);
    }
    // Bin i is the transfer-function entry i: its centre is at low + i / 255 of the domain.
    const ValueDomain& domain = histogram.domain;
    const auto valueOfBin = [&](std::size_t bin) {
        return volume.units().value(domain.low + (domain.high - domain.low) * double(bin) /
                                                     double(kTransferEntryCount - 1));
    };
    const double low = valueOfBin(lowBin), high = valueOfBin(highBin);
    return {std::abs(high - low), 0.5 * (low + high)};
}

}  // namespace voxscope::core
