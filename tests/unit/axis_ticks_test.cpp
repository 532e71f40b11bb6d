// Tick values for the transfer-function editor's value axis, checked by hand.
#include "core/base/axis_ticks.h"

#include <gtest/gtest.h>

namespace voxscope::core {
namespace {

using Ticks = std::vector<double>;

TEST(AxisTicks, EightBitValuesGetFiftiesAtMostSix) {
    EXPECT_EQ(axisTicks(0, 255, 6), (Ticks{0, 50, 100, 150, 200, 250}));
}

TEST(AxisTicks, HounsfieldUnitsGetThousands) {
    EXPECT_EQ(axisTicks(-1024, 3071, 6), (Ticks{-1000, 0, 1000, 2000, 3000}));
}

TEST(AxisTicks, FractionsAndRangesThatMissZero) {
    EXPECT_EQ(axisTicks(762.5, 5538.1, 5), (Ticks{1000, 2000, 3000, 4000, 5000}));
    const Ticks small = axisTicks(0.0, 1.0, 5);
    ASSERT_EQ(small.size(), 3u);  // step 0.5: 0, 0.5, 1 (0.2 would give six)
    EXPECT_DOUBLE_EQ(small[1], 0.5);
}

TEST(AxisTicks, NoTicksForAnEmptyRange) {
    EXPECT_TRUE(axisTicks(5, 5, 4).empty());
    EXPECT_TRUE(axisTicks(5, 1, 4).empty());
}

}  // namespace
}  // namespace voxscope::core
