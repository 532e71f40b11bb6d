// The colour legend: `voxscope render --legend` draws the transfer function's colours
// by value, in data units, at the right of the picture.
#include <gtest/gtest.h>

#include "cli_run.h"
#include "core/base/image.h"
#include "core/transfer/colour_legend.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using voxscope::test::ScratchDir;

// A 500 x 500 CPU picture of a phantom with the legend, under the default ramp.
Image renderWithLegend(const ScratchDir& dir, const std::string& source,
                       std::vector<std::string> extra = {}) {
    const auto png = dir.file("legend.png");
    std::vector<std::string> args = {"render", source,   "-o",      png.string(), "--renderer",
                                     "cpu",    "--size", "500x500", "--legend"};
    args.insert(args.end(), extra.begin(), extra.end());
    const test::CliRun result = test::runCommandLine(args);
    EXPECT_EQ(result.status, 0) << result.err;
    return readPng(png);
}

TEST(ColourLegend, TheLayoutOfA500PixelPicture) {
    const LegendLayout layout = LegendLayout::of(500, 500);
    EXPECT_EQ(layout.barTop, 100);     // 500 / 5
    EXPECT_EQ(layout.barBottom, 399);  // 500 - 100 - 1
    EXPECT_EQ(layout.barRight, 436);   // 500 - 48 - 16
    EXPECT_EQ(layout.barLeft, 421);    // 16 columns
    EXPECT_EQ(layout.stripLeft, 409);  // 10 columns, 2 before the bar
    EXPECT_EQ(layout.rowOf(255.0, {0.0, 255.0}), 100);
    EXPECT_EQ(layout.rowOf(0.0, {0.0, 255.0}), 399);
    EXPECT_EQ(layout.rowOf(100.0, {0.0, 255.0}), 282);  // 100 + 155 / 255 * 299 = 281.75
}

TEST(ColourLegend, TheRampsGreyAtEachValuesHeight) {
    ScratchDir dir;
    // An 8-bit phantom: the ramp over [0, 255], entry i grey i / 255.
    const Image image = renderWithLegend(dir, "phantom:marschner-lobb:16");
    const int column = 428;                                               // the bar's middle
    EXPECT_EQ(image.at(column, 100), glm::vec4(1.0f));                    // 255: white
    EXPECT_EQ(image.at(column, 399), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));  // 0: black
    // Row 250: 255 - 255 * 150 / 299 = 127.07, grey 127 of 255.
    EXPECT_EQ(image.at(column, 250), glm::vec4(glm::vec3(127.0f / 255.0f), 1.0f));
    // The tick at 100 is a white line right of the bar at row 282.
    EXPECT_EQ(image.at(438, 282), glm::vec4(1.0f));
    // The opacity strip: the ramp's opacity 1 at the top fills it, 0 at the bottom leaves it
    // dark.
    EXPECT_EQ(image.at(409, 100), glm::vec4(1.0f));
    EXPECT_EQ(image.at(418, 100), glm::vec4(1.0f));
    EXPECT_EQ(image.at(409, 399), glm::vec4(glm::vec3(38.0f / 255.0f), 1.0f));  // 0.15 grey
}

TEST(ColourLegend, ARangeInDataUnitsLabelsItsValues) {
    ScratchDir dir;
    // A 16-bit phantom over --tf-range 0,2000: 996.7 at row 250, the ramp's grey 127 again.
    const Image image = renderWithLegend(dir, "phantom:shepp-logan:16", {"--tf-range", "0,2000"});
    EXPECT_EQ(image.at(428, 250), glm::vec4(glm::vec3(127.0f / 255.0f), 1.0f));
    // Ticks at 0, 500, ... 2000: 500 at row 100 + 0.75 * 299 = 324.25.
    EXPECT_EQ(image.at(438, 324), glm::vec4(1.0f));
    EXPECT_EQ(image.at(438, 100), glm::vec4(1.0f));  // 2000 at the top
}

}  // namespace
}  // namespace voxscope::core
