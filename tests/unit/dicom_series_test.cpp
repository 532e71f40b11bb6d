// The order and grid of a DICOM series from its headers alone (no files).
#include "core/io/medical/dicom_series.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace voxscope::core::medical {
namespace {

using testing::HasSubstr;

const InputErrorSource kFolder("series/");

// A 4x4 slice named after its place, at position along (0, cos t, sin t) tilted t about x.
DicomSlice slice(std::string name, double along, double tilt = 0.0) {
    DicomSlice s;
    s.file = std::move(name);
    s.rows = s.columns = 4;
    s.columnDirection = {0.0, std::cos(tilt), -std::sin(tilt)};
    const glm::dvec3 normal = glm::cross(s.rowDirection, s.columnDirection);
    s.position = along * normal;
    s.hasPosition = true;
    return s;
}

std::string stackError(std::vector<DicomSlice> slices) {
    try {
        stackSlices(std::move(slices), kFolder);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "the slices were stacked";
    return {};
}

TEST(DicomSeries, SortsByPositionAlongTheNormal) {
    const double tilt = 0.108;  // oblique, as mr-oblique
    const SliceStack stack = stackSlices(
        {slice("b", 2.5, tilt), slice("c", -2.5, tilt), slice("a", 0.0, tilt)}, kFolder);
    ASSERT_EQ(stack.slices.size(), 3u);
    EXPECT_EQ(stack.slices[0].file, "c");
    EXPECT_EQ(stack.slices[1].file, "a");
    EXPECT_EQ(stack.slices[2].file, "b");
    EXPECT_NEAR(stack.spacing.z, 2.5, 1e-12);
    EXPECT_NEAR(stack.placement.origin.y, -2.5 * std::sin(tilt), 1e-12);
    EXPECT_NEAR(stack.placement.axes[2].z, std::cos(tilt), 1e-12);
}

TEST(DicomSeries, ASingleImageTakesSpacingBetweenSlicesElseThicknessElseOneMillimetre) {
    DicomSlice image = slice("a", 0.0);
    EXPECT_EQ(stackSlices({image}, kFolder).spacing.z, 1.0);
    image.sliceThickness = 5.0;
    EXPECT_EQ(stackSlices({image}, kFolder).spacing.z, 5.0);
    image.spacingBetweenSlices = 6.0;  // centre to centre, the better measure
    EXPECT_EQ(stackSlices({image}, kFolder).spacing.z, 6.0);
}

TEST(DicomSeries, RefusesUnevenGaps) {
    EXPECT_THAT(stackError({slice("a", 0), slice("b", 1), slice("c", 3)}),
                HasSubstr("series/: series: expected evenly spaced slices (not resampled), found "
                          "gaps from 1 mm to 2 mm"));
}

TEST(DicomSeries, RefusesTwoImagesAtOnePosition) {
    EXPECT_THAT(stackError({slice("a", 0), slice("b", 1), slice("c", 1)}),
                HasSubstr("expected one image at each slice position"));
}

TEST(DicomSeries, RefusesGantryTilt) {
    // Slices stacked along y while their normal is z: each shifted within its plane.
    std::vector<DicomSlice> slices = {slice("a", 0), slice("b", 1), slice("c", 2)};
    for (DicomSlice& s : slices) {
        s.position.y = 0.5 * s.position.z;
    }
    EXPECT_THAT(stackError(slices), HasSubstr("within their plane (gantry tilt)"));
}

TEST(DicomSeries, RefusesImagesOfDifferentSizes) {
    std::vector<DicomSlice> slices = {slice("a", 0), slice("b", 1)};
    slices[1].rows = 8;
    EXPECT_THAT(stackError(slices), HasSubstr("expected images of one size (4x4), found 4x8 in b"));
}

}  // namespace
}  // namespace voxscope::core::medical
