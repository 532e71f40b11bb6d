// A folder's DICOM headers split into stacks, and the stack a selector or a file names (no files).
#include "core/io/medical/dicom_stacks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace voxscope::core::medical {
namespace {

using testing::HasSubstr;

const InputErrorSource kFolder("study/");
constexpr const char* kSeries = "1.2.826.0.1.3680043.2.1125.7";

// A 4x4 axial image of kSeries at z = along.
DicomSlice axial(std::string name, double along) {
    DicomSlice s;
    s.file = std::move(name);
    s.seriesUid = kSeries;
    s.rows = s.columns = 4;
    s.position = {0.0, 0.0, along};
    s.hasPosition = true;
    return s;
}

// The image's rows along x, its columns turned by degrees about x from +y towards -z.
DicomSlice tilted(std::string name, double degrees) {
    DicomSlice s = axial(std::move(name), 0.0);
    const double t = degrees * std::numbers::pi / 180.0;
    s.columnDirection = {0.0, std::cos(t), -std::sin(t)};
    return s;
}

// A coronal localiser: rows along x (to the left), columns down (-z), normal along y.
DicomSlice coronalLocaliser(std::string name) {
    DicomSlice s = axial(std::move(name), 0.0);
    s.rows = s.columns = 8;
    s.columnDirection = {0.0, 0.0, -1.0};
    return s;
}

std::string chooseError(const std::vector<DicomStack>& stacks, std::string_view selector) {
    try {
        chosenStack(stacks, selector, {}, kFolder);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "a stack was chosen";
    return {};
}

TEST(DicomStacks, ALocaliserInsideASeriesIsAStackOfItsOwn) {
    const std::vector<DicomStack> stacks =
        splitIntoStacks({axial("a", 0), coronalLocaliser("scout"), axial("b", 2), axial("c", 4)});
    ASSERT_EQ(stacks.size(), 2u);
    EXPECT_EQ(stacks[0].summary.uid, kSeries);
    EXPECT_EQ(stacks[0].summary.stack, 0);
    EXPECT_EQ(stacks[0].summary.images, 3);
    EXPECT_EQ(stacks[0].summary.orientation, "axial");
    EXPECT_EQ(stacks[1].summary.stack, 1);
    EXPECT_EQ(stacks[1].summary.images, 1);
    EXPECT_EQ(stacks[1].summary.orientation, "coronal");
    EXPECT_EQ(stacks[1].summary.columns, 8);
    EXPECT_EQ(stacks[1].slices[0].file, "scout");
}

TEST(DicomStacks, ASlabElsewhereIsAStackOfItsOwn) {
    // Five slices 2 mm apart at z 0..8 and three at z 100..104: a gap of 92 mm, 46 times the
    // median gap.
    std::vector<DicomSlice> slices;
    for (int i = 0; i < 5; ++i) {
        slices.push_back(axial("low" + std::to_string(i), 2.0 * i));
    }
    for (int i = 0; i < 3; ++i) {
        slices.push_back(axial("high" + std::to_string(i), 100.0 + 2.0 * i));
    }
    const std::vector<DicomStack> stacks = splitIntoStacks(slices);
    ASSERT_EQ(stacks.size(), 2u);
    EXPECT_EQ(stacks[0].summary.images, 5);
    EXPECT_EQ(stacks[1].summary.images, 3);
    EXPECT_EQ(stacks[1].summary.stack, 1);
    EXPECT_EQ(stacks[1].slices.front().file, "high0");
}

TEST(DicomStacks, AMissingSliceStaysInItsStack) {
    // A gap of twice the others is below kSlabGap: stackSlices refuses it as a missing slice.
    const std::vector<DicomStack> stacks =
        splitIntoStacks({axial("a", 0), axial("b", 1), axial("d", 3), axial("e", 4)});
    ASSERT_EQ(stacks.size(), 1u);
    EXPECT_EQ(stacks[0].summary.images, 4);
}

TEST(DicomStacks, CopiesAtOnePositionStayInOneStack) {
    const std::vector<DicomStack> stacks =
        splitIntoStacks({axial("a", 0), axial("b", 0), axial("c", 0)});
    ASSERT_EQ(stacks.size(), 1u);
    EXPECT_EQ(stacks[0].summary.images, 3);
}

TEST(DicomStacks, StacksAreNumberedWithinTheirSeriesAndListedByImages) {
    DicomSlice other = axial("other", 0);
    other.seriesUid = "1.2.826.0.1.3680043.2.1125.8";
    const std::vector<DicomStack> stacks = splitIntoStacks(
        {other, axial("a", 0), axial("b", 1), coronalLocaliser("scout"), axial("c", 2)});
    ASSERT_EQ(stacks.size(), 3u);
    EXPECT_EQ(stacks[0].summary.selector(), kSeries);
    EXPECT_EQ(stacks[0].summary.images, 3);
    // Two stacks of one image: the order of their series' UIDs.
    EXPECT_EQ(stacks[1].summary.selector(), std::string(kSeries) + ":1");
    EXPECT_EQ(stacks[2].summary.selector(), "1.2.826.0.1.3680043.2.1125.8");
}

TEST(DicomStacks, OrientationFollowsTheSliceNormalWithinThirtyDegrees) {
    EXPECT_EQ(orientationName(axial("a", 0)), "axial");
    EXPECT_EQ(orientationName(coronalLocaliser("c")), "coronal");
    DicomSlice sagittal = axial("s", 0);
    sagittal.rowDirection = {0.0, 1.0, 0.0};
    sagittal.columnDirection = {0.0, 0.0, -1.0};  // normal (-1, 0, 0)
    EXPECT_EQ(orientationName(sagittal), "sagittal");
    EXPECT_EQ(orientationName(tilted("t", 29.0)), "axial");  // normal 29 degrees from S
    EXPECT_EQ(orientationName(tilted("t", 31.0)), "oblique");
    EXPECT_EQ(orientationName(tilted("t", 45.0)), "oblique");
    EXPECT_EQ(orientationName(tilted("t", 61.0)), "coronal");  // 29 degrees from P
}

TEST(DicomStacks, ASelectorOrANamedFilePicksItsStack) {
    const std::vector<DicomStack> stacks =
        splitIntoStacks({axial("a", 0), coronalLocaliser("scout"), axial("b", 2), axial("c", 4)});
    EXPECT_EQ(chosenStack(stacks, "", {}, kFolder).summary.images, 3);
    EXPECT_EQ(chosenStack(stacks, "", "scout", kFolder).summary.stack, 1);  // a named file's own
    EXPECT_EQ(chosenStack(stacks, "", "b", kFolder).summary.stack, 0);
    EXPECT_EQ(chosenStack(stacks, kSeries, "scout", kFolder).summary.stack, 0);  // --series wins
    EXPECT_EQ(chosenStack(stacks, std::string(kSeries) + ":1", {}, kFolder).slices[0].file,
              "scout");
    EXPECT_THAT(chooseError(stacks, std::string(kSeries) + ":2"),
                HasSubstr("expected a series with UID " + std::string(kSeries) +
                          ":2, found 2 other stacks"));
    EXPECT_THAT(chooseError(stacks, std::string(kSeries) + ":x"),
                HasSubstr("expected UID or UID:stack"));
}

}  // namespace
}  // namespace voxscope::core::medical
