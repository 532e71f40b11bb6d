// Transfer-function peaks kept as objects: the rule that lays them over the base
// entries, checked by hand on a zero base.
#include <gtest/gtest.h>

#include <cmath>

#include "core/transfer/transfer_peaks.h"

namespace voxscope::core {
namespace {

TransferFunction zeroFunction() {
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        function.setEntry(i, glm::vec4(0.0f));
    }
    return function;
}

// Range 0..255: entry i is value i, so the peak's centre and width read in entries.
constexpr DataRange kEntryRange{0.0, 255.0};

TEST(TransferPeaks, OnAZeroBaseTheCentreHasThePeaksOpacityAndOneWidthAwayExpMinusAHalf) {
    const TransferPeak peak{100.0, 10.0, glm::vec4(0.2f, 0.4f, 1.0f, 0.8f)};
    const TransferFunction function = applyPeaks(zeroFunction(), {peak}, kEntryRange);
    EXPECT_FLOAT_EQ(function.entry(100).a, 0.8f);
    EXPECT_FLOAT_EQ(function.entry(100).b, 1.0f);   // weight 1: the peak's colour itself
    const float oneWidth = 0.8f * std::exp(-0.5f);  // 0.4852
    EXPECT_NEAR(function.entry(110).a, oneWidth, 1e-6f);
    EXPECT_NEAR(function.entry(90).a, oneWidth, 1e-6f);  // symmetric
    // The colour moves from black towards the peak's by the same weight.
    EXPECT_NEAR(function.entry(110).g, 0.4f * std::exp(-0.5f), 1e-6f);
    EXPECT_NEAR(function.entry(120).a, 0.8f * std::exp(-2.0f), 1e-6f);  // two widths
    // 10 widths away the weight is exp(-50) = 2e-22: nothing a picture can show.
    EXPECT_NEAR(function.entry(200).a, 0.8f * std::exp(-50.0f), 1e-26f);
    EXPECT_LT(function.entry(200).a, 1e-21f);
}

TEST(TransferPeaks, TheCentreAndWidthAreInDataUnitsOverTheRange) {
    // Range -1000..1550 HU: entry i is -1000 + 10 i HU, so 0 HU is entry 100 and 50 HU is
    // 5 entries.
    const TransferPeak peak{0.0, 50.0, glm::vec4(1.0f)};
    const TransferFunction function = applyPeaks(zeroFunction(), {peak}, {-1000.0, 1550.0});
    EXPECT_FLOAT_EQ(function.entry(100).a, 1.0f);
    EXPECT_NEAR(function.entry(105).a, std::exp(-0.5f), 1e-6f);
}

TEST(TransferPeaks, OpacityIsTheLargerOfTheBasesAndThePeaks) {
    TransferFunction base = zeroFunction();
    base.setEntry(100, glm::vec4(0.0f, 0.0f, 0.0f, 0.9f));
    base.setEntry(110, glm::vec4(0.0f, 0.0f, 0.0f, 0.1f));
    const TransferPeak peak{100.0, 10.0, glm::vec4(1.0f, 0.0f, 0.0f, 0.5f)};
    const TransferFunction function = applyPeaks(base, {peak}, kEntryRange);
    EXPECT_FLOAT_EQ(function.entry(100).a, 0.9f);  // the base's is larger
    EXPECT_NEAR(function.entry(110).a, 0.5f * std::exp(-0.5f), 1e-6f);
}

TEST(TransferPeaks, NoPeaksLeaveTheBaseAndTwoApplyInTurn) {
    const TransferFunction ramp;
    EXPECT_EQ(applyPeaks(ramp, {}, kEntryRange), ramp);
    const TransferPeak first{50.0, 5.0, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)};
    const TransferPeak second{50.0, 5.0, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f)};
    // At the shared centre the second peak's colour wins whole (weight 1): the order counts.
    EXPECT_EQ(applyPeaks(ramp, {first, second}, kEntryRange).entry(50),
              glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_EQ(applyPeaks(applyPeaks(ramp, {first}, kEntryRange), {second}, kEntryRange),
              applyPeaks(ramp, {first, second}, kEntryRange));
}

}  // namespace
}  // namespace voxscope::core
