#include "core/io/medical/dicom_series.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace voxscope::core::medical {

namespace {

// Headers print positions with a few decimals; gaps may differ by this fraction of their mean
// (and orientations by this much per cosine) and still count as even (as parallel).
constexpr double kGapTolerance = 0.01;
constexpr double kCosineTolerance = 1e-4;

std::string mm(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g mm", value);
    return text;
}

void checkSameGrid(const std::vector<DicomSlice>& slices, const InputErrorSource& err) {
    const DicomSlice& first = slices.front();
    for (const DicomSlice& slice : slices) {
        if (slice.rows != first.rows || slice.columns != first.columns) {
            err.fail("series",
                     "images of one size (" + std::to_string(first.columns) + "x" +
                         std::to_string(first.rows) + ")",
                     std::to_string(slice.columns) + "x" + std::to_string(slice.rows) + " in " +
                         slice.file);
        }
        const bool parallel =
            glm::all(glm::lessThan(glm::abs(slice.rowDirection - first.rowDirection),
                                   glm::dvec3(kCosineTolerance))) &&
            glm::all(glm::lessThan(glm::abs(slice.columnDirection - first.columnDirection),
                                   glm::dvec3(kCosineTolerance)));
        if (!parallel) {
            err.fail("series", "images of one orientation", "another one in " + slice.file);
        }
    }
}

void checkEvenGaps(const std::vector<double>& along, const InputErrorSource& err) {
    const double mean = (along.back() - along.front()) / double(along.size() - 1);
    double smallest = mean, largest = mean;
    for (std::size_t i = 1; i < along.size(); ++i) {
        smallest = std::min(smallest, along[i] - along[i - 1]);
        largest = std::max(largest, along[i] - along[i - 1]);
    }
    if (smallest <= kGapTolerance * mean) {
        err.fail("series", "one image at each slice position",
                 "two images at one position (a gap of " + mm(smallest) + ")");
    }
    if (largest - smallest > kGapTolerance * mean) {
        err.fail("series", "evenly spaced slices (not resampled)",
                 "gaps from " + mm(smallest) + " to " + mm(largest) + " (a slice missing?)");
    }
}

}  // namespace

SliceStack stackSlices(std::vector<DicomSlice> slices, const InputErrorSource& err) {
    checkSameGrid(slices, err);
    const DicomSlice& first = slices.front();
    const glm::dvec3 normal = glm::normalize(glm::cross(first.rowDirection, first.columnDirection));
    const auto along = [&](const DicomSlice& s) { return glm::dot(s.position, normal); };
    std::stable_sort(slices.begin(), slices.end(),
                     [&](const DicomSlice& a, const DicomSlice& b) { return along(a) < along(b); });

    SliceStack stack;
    stack.spacing = glm::dvec3(first.pixelSpacing, 1.0);
    if (slices.size() > 1) {
        std::vector<double> positions;
        for (const DicomSlice& slice : slices) {
            if (!slice.hasPosition) {
                err.fail("series", "an ImagePositionPatient in every image",
                         "none in " + slice.file);
            }
            positions.push_back(along(slice));
        }
        checkEvenGaps(positions, err);
        const glm::dvec3 offset = slices.back().position - slices.front().position;
        const glm::dvec3 inPlane = offset - glm::dot(offset, normal) * normal;
        if (glm::length(inPlane) > kGapTolerance * glm::length(offset)) {
            err.fail(
                "series", "slices stacked along their normal (not resampled)",
                "slices shifted " + mm(glm::length(inPlane)) + " within their plane (gantry tilt)");
        }
        stack.spacing.z = (positions.back() - positions.front()) / double(positions.size() - 1);
    }
    stack.placement.origin = slices.front().position;
    stack.placement.axes = glm::dmat3(glm::normalize(first.rowDirection),
                                      glm::normalize(first.columnDirection), normal);
    stack.slices = std::move(slices);
    return stack;
}

}  // namespace voxscope::core::medical
