// Loads the real volumes of ../shared/data; each test skips with a message when it is absent.
#include <gtest/gtest.h>

#include "core/io/raw_loader.h"
#include "core/volume/histogram.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using voxscope::test::realDataFile;

TEST(RealData, Lobster) {
    const auto path = realDataFile("lobster.raw");
    VOXSCOPE_REQUIRE_DATA(path);
    const Volume volume = loadRaw(path);
    EXPECT_EQ(volume.dims(), glm::ivec3(120, 120, 34));
    EXPECT_EQ(volume.type(), VoxelType::UInt8);
    EXPECT_FLOAT_EQ(volume.spacing().x, 2.508f);
    EXPECT_FLOAT_EQ(volume.spacing().y, 2.700f);
    EXPECT_FLOAT_EQ(volume.spacing().z, 2.306f);
    EXPECT_EQ(volume.valueRange().min, 0);
    EXPECT_EQ(volume.valueRange().max, 255);
    const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
    EXPECT_EQ(histogram.total(), 120u * 120u * 34u);
}

TEST(RealData, CtHead16Bit) {
    const auto path = realDataFile("cthead16.raw");
    VOXSCOPE_REQUIRE_DATA(path);
    const Volume volume = loadRaw(path);
    EXPECT_EQ(volume.dims(), glm::ivec3(256, 256, 113));
    EXPECT_EQ(volume.type(), VoxelType::UInt16);
    EXPECT_EQ(volume.spacing(), glm::vec3(1.0f, 1.0f, 2.0f));
    EXPECT_EQ(volume.valueRange().min, 0);
    EXPECT_EQ(volume.valueRange().max, 3272);
    // The 16-bit domain follows the data: entry 255 is the largest value, not 65535.
    const ValueDomain domain = defaultValueDomain(volume);
    EXPECT_EQ(domain.low, 0.0f);
    EXPECT_EQ(domain.high, 3272.0f);
    const Histogram histogram = computeHistogram(volume, domain);
    EXPECT_EQ(histogram.total(), volume.voxelCount());
    EXPECT_GT(histogram.counts[255], 0u);
}

TEST(RealData, HeadMriUsesTheFixed8BitDomain) {
    const auto path = realDataFile("head.raw");
    VOXSCOPE_REQUIRE_DATA(path);
    const Volume volume = loadRaw(path);
    EXPECT_EQ(volume.dims(), glm::ivec3(128, 128, 84));
    EXPECT_EQ(volume.valueRange().max, 202);
    const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
    // Entry i is value i for 8-bit data, so nothing lands above the largest value.
    EXPECT_GT(histogram.counts[202], 0u);
    EXPECT_EQ(histogram.counts[203], 0u);
}

}  // namespace
}  // namespace voxscope::core
