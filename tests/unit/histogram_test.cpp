#include "core/volume/histogram.h"

#include <gtest/gtest.h>

#include "core/volume/volume.h"

namespace voxscope::core {
namespace {

Volume volume8(std::initializer_list<std::uint8_t> values) {
    Volume volume({int(values.size()), 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
    std::copy(values.begin(), values.end(), volume.voxels8().begin());
    volume.updateValueRange();
    return volume;
}

Volume volume16(std::initializer_list<std::uint16_t> values) {
    Volume volume({int(values.size()), 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt16);
    std::copy(values.begin(), values.end(), volume.voxels16().begin());
    volume.updateValueRange();
    return volume;
}

TEST(Histogram, EightBitBinIsTheValue) {
    const Volume volume = volume8({0, 7, 7, 7, 200, 255, 255});
    const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
    EXPECT_EQ(histogram.counts[0], 1u);
    EXPECT_EQ(histogram.counts[7], 3u);
    EXPECT_EQ(histogram.counts[200], 1u);
    EXPECT_EQ(histogram.counts[255], 2u);
    EXPECT_EQ(histogram.total(), 7u);
    EXPECT_EQ(histogram.largestCount(), 3u);
}

TEST(Histogram, SixteenBitSpansMinToMax) {
    // Domain [100, 610]: entry i sits at 100 + 2 i, so value 102 is entry 1 and 610 is entry 255;
    // 103 lies halfway between entries 1 and 2 and rounds up to 2.
    const Volume volume = volume16({100, 102, 103, 354, 610});
    const ValueDomain domain = defaultValueDomain(volume);
    EXPECT_EQ(domain.low, 100.0f);
    EXPECT_EQ(domain.high, 610.0f);
    const Histogram histogram = computeHistogram(volume, domain);
    EXPECT_EQ(histogram.counts[0], 1u);
    EXPECT_EQ(histogram.counts[1], 1u);
    EXPECT_EQ(histogram.counts[2], 1u);
    EXPECT_EQ(histogram.counts[127], 1u);
    EXPECT_EQ(histogram.counts[255], 1u);
    EXPECT_EQ(histogram.total(), 5u);
}

TEST(Histogram, ValuesOutsideAUserWindowCountInTheEndBins) {
    const Volume volume = volume16({0, 50, 1000, 5000});
    const Histogram histogram = computeHistogram(volume, ValueDomain{100.0f, 355.0f});
    EXPECT_EQ(histogram.counts[0], 2u);
    EXPECT_EQ(histogram.counts[255], 2u);
}

TEST(Histogram, AZoomedViewSkipsTheValuesOutsideIt) {
    // Domain [100, 355]: entry i is value 100 + i; 99.5 and 355.5 are the bins' outer edges.
    const Volume volume = volume16({0, 50, 99, 100, 101, 355, 356, 5000});
    const Histogram histogram =
        computeHistogram(volume, ValueDomain{100.0f, 355.0f}, OutsideValues::Skip);
    EXPECT_EQ(histogram.counts[0], 1u);  // 100 only
    EXPECT_EQ(histogram.counts[1], 1u);
    EXPECT_EQ(histogram.counts[255], 1u);  // 355 only
    EXPECT_EQ(histogram.total(), 3u);
}

TEST(Histogram, ConstantVolumeFallsInTheFirstBin) {
    const Volume volume = volume16({42, 42, 42});
    const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
    EXPECT_EQ(histogram.counts[0], 3u);
    EXPECT_EQ(histogram.total(), 3u);
}

TEST(Histogram, CountsSumToTheVoxelCountForEveryLengthModFour) {
    // The counting loop is unrolled by four; lengths 1..9 cover every remainder.
    for (int n = 1; n <= 9; ++n) {
        Volume volume({n, 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
        for (int i = 0; i < n; ++i) {
            volume.voxels8()[i] = static_cast<std::uint8_t>(i * 30);
        }
        volume.updateValueRange();
        const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
        EXPECT_EQ(histogram.total(), std::uint64_t(n));
        EXPECT_EQ(histogram.counts[(n - 1) * 30], 1u);
    }
}

}  // namespace
}  // namespace voxscope::core
