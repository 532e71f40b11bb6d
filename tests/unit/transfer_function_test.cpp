#include "core/transfer/transfer_function.h"

#include <gtest/gtest.h>

namespace voxscope::core {
namespace {

constexpr Channels kRedOnly{true, false, false, false};
constexpr Channels kAlphaOnly{false, false, false, true};

TEST(TransferFunction, DefaultIsTheRamp) {
    const TransferFunction function;
    EXPECT_EQ(function.entry(0), glm::vec4(0.0f));
    EXPECT_EQ(function.entry(255), glm::vec4(1.0f));
    EXPECT_EQ(function.entry(51), glm::vec4(0.2f));
}

TEST(TransferFunction, DrawLineSetsOnlyTheChosenChannels) {
    TransferFunction function;
    function.drawLine(10, 0.75f, 10, 0.75f, kRedOnly);
    EXPECT_EQ(function.entry(10).r, 0.75f);
    EXPECT_EQ(function.entry(10).g, TransferFunction::rampEntry(10).g);
    EXPECT_EQ(function.entry(10).b, TransferFunction::rampEntry(10).b);
    EXPECT_EQ(function.entry(10).a, TransferFunction::rampEntry(10).a);
    EXPECT_EQ(function.entry(9), TransferFunction::rampEntry(9));
    EXPECT_EQ(function.entry(11), TransferFunction::rampEntry(11));
}

TEST(TransferFunction, DrawLineFillsEveryEntryBetweenTwoMouseEvents) {
    // A fast stroke from (200, 1.0) back to (100, 0.0): every entry in between lies on the line.
    TransferFunction function;
    function.drawLine(200, 1.0f, 100, 0.0f, kAlphaOnly);
    for (int i = 100; i <= 200; ++i) {
        EXPECT_NEAR(function.entry(i).a, (i - 100) / 100.0f, 1e-6f) << "entry " << i;
        EXPECT_EQ(function.entry(i).r, TransferFunction::rampEntry(i).r);
    }
    EXPECT_EQ(function.entry(99).a, TransferFunction::rampEntry(99).a);
    EXPECT_EQ(function.entry(201).a, TransferFunction::rampEntry(201).a);
}

TEST(TransferFunction, DrawLineClampsPositionsAndValues) {
    TransferFunction function;
    function.drawLine(-20, 2.0f, 300, -1.0f, Channels::all());
    EXPECT_EQ(function.entry(0), glm::vec4(1.0f));
    EXPECT_EQ(function.entry(255), glm::vec4(0.0f));
}

TEST(TransferFunction, SmoothKeepsAConstantCurveExactlyConstant) {
    TransferFunction function;
    function.drawLine(0, 0.3f, 255, 0.3f, kRedOnly);
    function.smooth(kRedOnly);
    for (int i = 0; i < 256; ++i) {
        EXPECT_EQ(function.entry(i).r, 0.3f) << "entry " << i;
    }
}

TEST(TransferFunction, SmoothSpreadsASpikeOverTheKernelAndKeepsItsMass) {
    TransferFunction function;
    function.drawLine(0, 0.0f, 255, 0.0f, Channels::all());
    function.drawLine(128, 1.0f, 128, 1.0f, kRedOnly);
    function.drawLine(128, 1.0f, 128, 1.0f, kAlphaOnly);
    function.smooth(kRedOnly);
    // Far from the borders the spike becomes the normalised kernel: it sums to 1, peaks at the
    // centre with 1 / sum(exp(-k^2 / 8)) for |k| <= 6, and is zero beyond the radius.
    double mass = 0.0, kernelSum = 0.0;
    for (int i = 0; i < 256; ++i) {
        mass += function.entry(i).r;
    }
    for (int k = -6; k <= 6; ++k) {
        kernelSum += std::exp(-k * k / 8.0);
    }
    EXPECT_NEAR(mass, 1.0, 1e-5);
    EXPECT_NEAR(function.entry(128).r, 1.0 / kernelSum, 1e-6);
    EXPECT_EQ(function.entry(128 - 7).r, 0.0f);
    EXPECT_EQ(function.entry(128 + 7).r, 0.0f);
    EXPECT_GT(function.entry(128 + 6).r, 0.0f);
    // Alpha was not selected: its spike is untouched.
    EXPECT_EQ(function.entry(128).a, 1.0f);
    EXPECT_EQ(function.entry(127).a, 0.0f);
}

TEST(TransferFunction, SmoothClampsAtTheBorders) {
    // Ones at entries 0..2, zeros after. Clamping repeats entry 0 to the left, so entry 0 sees
    // ones over 9 of its 13 taps: above 1/2, below 1. Entry 3 sees ones over 6 taps: below 1/2.
    TransferFunction function;
    function.drawLine(0, 1.0f, 2, 1.0f, kRedOnly);
    function.drawLine(3, 0.0f, 255, 0.0f, kRedOnly);
    function.smooth(kRedOnly);
    EXPECT_GT(function.entry(0).r, 0.5f);
    EXPECT_LT(function.entry(0).r, 1.0f);
    EXPECT_LT(function.entry(3).r, 0.5f);
}

TEST(TransferFunction, ResetRestoresOnlyTheChosenChannels) {
    TransferFunction function;
    function.drawLine(0, 0.5f, 255, 0.5f, Channels::all());
    function.reset(kAlphaOnly);
    for (int i = 0; i < 256; ++i) {
        EXPECT_EQ(function.entry(i).a, TransferFunction::rampEntry(i).a);
        EXPECT_EQ(function.entry(i).r, 0.5f);
        EXPECT_EQ(function.entry(i).b, 0.5f);
    }
}

TEST(TransferFunction, LookupIsLinearBetweenEntriesAndClampedAtTheEnds) {
    TransferFunction function;
    function.drawLine(10, 0.2f, 10, 0.2f, Channels::all());
    function.drawLine(11, 0.6f, 11, 0.6f, Channels::all());
    EXPECT_EQ(function.lookup(10.0f), glm::vec4(0.2f));
    EXPECT_NEAR(function.lookup(10.25f).r, 0.3f, 1e-6f);
    EXPECT_EQ(function.lookup(-5.0f), function.entry(0));
    EXPECT_EQ(function.lookup(300.0f), function.entry(255));
    EXPECT_EQ(function.lookup(255.0f), function.entry(255));
}

TEST(TransferFunction, ClassifyMaps16BitValuesThroughTheDomain) {
    // Domain [1000, 3550]: entry i sits at 1000 + 10 i.
    TransferFunction function;
    const ValueDomain domain{1000.0f, 3550.0f};
    EXPECT_EQ(function.classify(1000.0f, domain), function.entry(0));
    EXPECT_EQ(function.classify(3550.0f, domain), function.entry(255));
    EXPECT_NEAR(function.classify(2270.0f, domain).a, 127.0f / 255.0f, 1e-6f);
    EXPECT_NEAR(function.classify(2275.0f, domain).a, 127.5f / 255.0f, 1e-6f);
    EXPECT_EQ(domain.nearestEntry(2275.0f), 128);
    EXPECT_EQ(domain.nearestEntry(2274.0f), 127);
}

}  // namespace
}  // namespace voxscope::core
