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
        if (!sameOrientation(slice, first)) {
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

// PS3.3 C.7.6.2.1.1: SpacingBetweenSlices is centre to centre, SliceThickness the nominal
// thickness, which for an image alone is the best guess of the space it stands for.
double singleImageSpacing(const DicomSlice& image) {
    if (image.spacingBetweenSlices > 0) {
        return image.spacingBetweenSlices;
    }
    return image.sliceThickness > 0 ? image.sliceThickness : 1.0;
}

}  // namespace

glm::dvec3 sliceNormal(const DicomSlice& slice) {
    return glm::normalize(glm::cross(slice.rowDirection, slice.columnDirection));
}

bool sameOrientation(const DicomSlice& a, const DicomSlice& b) {
    return glm::all(glm::lessThan(glm::abs(a.rowDirection - b.rowDirection),
                                  glm::dvec3(kCosineTolerance))) &&
           glm::all(glm::lessThan(glm::abs(a.columnDirection - b.columnDirection),
                                  glm::dvec3(kCosineTolerance)));
}

// The spacing of positions stacked in this order along axis (a unit vector); refused where
// the gaps are uneven or the positions shift within their plane.
double stackedSpacing(const std::vector<glm::dvec3>& positions, glm::dvec3 axis,
                      const InputErrorSource& err) {
    std::vector<double> along;
    for (const glm::dvec3& position : positions) {
        along.push_back(glm::dot(position, axis));
    }
    checkEvenGaps(along, err);
    const glm::dvec3 offset = positions.back() - positions.front();
    const glm::dvec3 inPlane = offset - glm::dot(offset, axis) * axis;
    if (glm::length(inPlane) > kGapTolerance * glm::length(offset)) {
        err.fail(
            "series", "slices stacked along their normal (not resampled)",
            "slices shifted " + mm(glm::length(inPlane)) + " within their plane (gantry tilt)");
    }
    return (along.back() - along.front()) / double(along.size() - 1);
}

// One multi-frame image: its frames stay in file order, so the third axis runs from the first
// frame towards the last, along the normal or against it.
SliceStack stackFrames(DicomSlice image, const InputErrorSource& err) {
    const glm::dvec3 normal = sliceNormal(image);
    const std::vector<glm::dvec3>& frames = image.framePositions;
    const glm::dvec3 axis = glm::dot(frames.back() - frames.front(), normal) < 0 ? -normal : normal;
    SliceStack stack;
    stack.spacing = glm::dvec3(image.pixelSpacing, stackedSpacing(frames, axis, err));
    stack.placement.origin = frames.front();
    stack.placement.axes =
        glm::dmat3(glm::normalize(image.rowDirection), glm::normalize(image.columnDirection), axis);
    stack.slices = {std::move(image)};
    return stack;
}

SliceStack stackSlices(std::vector<DicomSlice> slices, const InputErrorSource& err) {
    checkSameGrid(slices, err);
    if (slices.size() == 1 && slices.front().framePositions.size() > 1) {
        return stackFrames(std::move(slices.front()), err);
    }
    const DicomSlice& first = slices.front();
    const glm::dvec3 normal = sliceNormal(first);
    const auto along = [&](const DicomSlice& s) { return glm::dot(s.position, normal); };
    std::stable_sort(slices.begin(), slices.end(),
                     [&](const DicomSlice& a, const DicomSlice& b) { return along(a) < along(b); });

    SliceStack stack;
    stack.spacing = glm::dvec3(first.pixelSpacing, singleImageSpacing(first));
    if (slices.size() > 1) {
        std::vector<glm::dvec3> positions;
        for (const DicomSlice& slice : slices) {
            if (!slice.hasPosition) {
                err.fail("series", "an ImagePositionPatient in every image",
                         "none in " + slice.file);
            }
            positions.push_back(slice.position);
        }
        stack.spacing.z = stackedSpacing(positions, normal, err);
    }
    stack.placement.origin = slices.front().position;
    stack.placement.axes = glm::dmat3(glm::normalize(first.rowDirection),
                                      glm::normalize(first.columnDirection), normal);
    stack.slices = std::move(slices);
    return stack;
}

}  // namespace voxscope::core::medical
