// The transfer function's range in data units (contracts section 5): --tf-range, and x in data
// units in saved files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "cli/render_command.h"
#include "cli/render_options.h"
#include "cli_run.h"
#include "core/base/image.h"
#include "core/base/input_error.h"
#include "core/io/transfer_function_io.h"
#include "test_files.h"

namespace voxscope::cli {
namespace {

using testing::HasSubstr;
using voxscope::test::ScratchDir;

// A CT preset in Hounsfield units: blue at -1000 HU to red at 3000 HU, opaque everywhere. At
// 1040 HU, 2040 of its 4000 HU: red 0.51, blue 0.49.
constexpr std::string_view kHounsfieldPreset = R"([{"Name": "hu", "RGBPoints": [
    -1000, 0, 0, 1,   3000, 1, 0, 0], "Points": [-1000, 1, 0.5, 0,   3000, 1, 0.5, 0]}])";

// A constant CT volume of 1040 HU, stored as 2064 with CT's usual intercept of -1024.
core::Volume constantCt() {
    core::Volume volume({4, 4, 4}, glm::vec3(1.0f), core::VoxelType::UInt16);
    std::ranges::fill(volume.voxels16(), std::uint16_t(2064));
    volume.updateValueRange();
    volume.setUnits({.offset = -1024.0, .scale = 1.0});
    return volume;
}

glm::vec4 colourAtTheVolumesValue(const std::string& tfRange, const ScratchDir& dir) {
    RenderOptions options;
    options.transferFunctionFile = dir.write("hu.json", kHounsfieldPreset).string();
    options.transferRange = tfRange;
    RenderJob job = makeRenderJob(options);
    const core::Volume volume = constantCt();
    const TransferLook look = loadTransferFunction(options, volume, job);
    return look.function.classify(2064.0f, look.domain);
}

TEST(TransferRange, FileKeepsAHounsfieldPresetOnItsHounsfieldValues) {
    ScratchDir dir;
    const glm::vec4 colour = colourAtTheVolumesValue("file", dir);
    EXPECT_NEAR(colour.r, 0.51f, 1e-5f);
    EXPECT_NEAR(colour.g, 0.0f, 1e-5f);
    EXPECT_NEAR(colour.b, 0.49f, 1e-5f);
    EXPECT_FLOAT_EQ(colour.a, 1.0f);
}

TEST(TransferRange, WithoutItThePresetIsStretchedOntoTheVolumesRange) {
    ScratchDir dir;
    // The constant volume's range is [1040, 1041] HU: its value is the preset's first point.
    EXPECT_EQ(colourAtTheVolumesValue("", dir), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    // Stretched onto a range given as LO,HI, the same as the file's own: 1040 HU again.
    EXPECT_NEAR(colourAtTheVolumesValue("-1000,3000", dir).r, 0.51f, 1e-5f);
    // Onto [1040, 1240] HU, 1040 HU is the low end: the first point's colour.
    EXPECT_EQ(colourAtTheVolumesValue("1040,1240", dir), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
}

TEST(TransferRange, TheRampOverARangeInDataUnits) {
    ScratchDir dir;
    RenderOptions options;
    options.transferRange = "840,1240";  // 1040 HU is the middle: entry 127.5 of the ramp
    RenderJob job = makeRenderJob(options);
    const core::Volume volume = constantCt();
    const TransferLook look = loadTransferFunction(options, volume, job);
    EXPECT_FLOAT_EQ(look.domain.low, 1864.0f);  // stored values: HU + 1024
    EXPECT_FLOAT_EQ(look.domain.high, 2264.0f);
    EXPECT_NEAR(look.function.classify(2064.0f, look.domain).r, 0.5f, 1e-6f);
}

TEST(TransferRange, ParsesLoHiAndRefusesAnEmptyOrReversedRange) {
    EXPECT_FALSE(core::parseTransferRange("").fromFile);
    EXPECT_FALSE(core::parseTransferRange("").range);
    EXPECT_TRUE(core::parseTransferRange("file").fromFile);
    EXPECT_EQ(core::parseTransferRange("-1000,3000.5").range, (core::DataRange{-1000.0, 3000.5}));
    for (const char* bad : {"3000,-1000", "5,5", "1,", ",2", "1;2", "a,b", "1,2,3", "inf,2"}) {
        try {
            core::parseTransferRange(bad);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const core::InputError& e) {
            EXPECT_EQ(std::string(e.what()),
                      "--tf-range: expected file, or LO,HI in data units with LO < HI, found '" +
                          std::string(bad) + "'");
        }
    }
}

TEST(TransferRange, TheCommandLineRefusesAReversedRangeInOneLine) {
    const test::CliRun result = test::runCommandLine(
        {"render", "phantom:shepp-logan:8", "-o", "/nonexistent/out.png", "--tf-range", "9,1"});
    EXPECT_EQ(result.status, 1);
    EXPECT_EQ(std::ranges::count(result.err, '\n'), 1) << result.err;
    EXPECT_THAT(result.err, HasSubstr("--tf-range: expected file, or LO,HI"));
}

TEST(TransferRange, FileNeedsAFileToTakeItsRangeFrom) {
    RenderOptions options;
    options.transferRange = "file";
    // Refused with the other options, before any volume is read.
    EXPECT_THROW(makeRenderJob(options), core::InputError);
}

TEST(TransferRange, ASavedFunctionKeepsItsXInDataUnits) {
    core::TransferFunction function;
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        function.setEntry(i, {float(i % 7) / 7.0f, 0.25f, float(i) / 300.0f, float(i % 3) / 3.0f});
    }
    const core::DataRange range{-1000.0, 3000.0};
    const std::string text = core::formatTransferFunction(function, "saved", range);
    EXPECT_THAT(text, HasSubstr("\n      -1000, "));               // entry 0 at the low end
    EXPECT_THAT(text, HasSubstr("\n      3000, "));                // entry 255 at the high end
    EXPECT_THAT(text, HasSubstr("\n      -984.3137254901961, "));  // entry 1: -1000 + 4000 / 255
    const core::NamedTransferFunction read =
        core::parseTransferFunction(text, "saved.json", {}, core::PresetX::DataUnits);
    EXPECT_EQ(read.fileRange, range);
    EXPECT_EQ(read.function, function);
    // Stretched (no --tf-range), the same entries: both lists span the same x.
    EXPECT_EQ(core::parseTransferFunction(text, "saved.json").function, function);
}

TEST(TransferRange, TheDefaultSaveStillWritesEntryNumbers) {
    const std::string text = core::formatTransferFunction(core::TransferFunction(), "ramp");
    EXPECT_THAT(text, HasSubstr("\n      0, 0, 0, 0,\n      1, "));
    EXPECT_THAT(text, HasSubstr("\n      255, 1, 1, 1\n"));
}

}  // namespace
}  // namespace voxscope::cli
