#include "core/io/transfer_function_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "core/base/input_error.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using voxscope::test::fixtureFile;
using voxscope::test::ScratchDir;

// The message parseTransferFunction gives for this text; fails the test if it is accepted.
std::string refusal(std::string_view json, std::string_view presetName = {}) {
    try {
        parseTransferFunction(json, "test.json", presetName);
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("test.json"));
        EXPECT_THAT(e.what(), HasSubstr("expected"));
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << json;
    return {};
}

TransferFunction randomFunction(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    TransferFunction function;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        function.setEntry(i, {unit(random), unit(random), unit(random), unit(random)});
    }
    return function;
}

TEST(TransferFunctionFile, SaveThenLoadIsBitExact) {
    ScratchDir dir;
    const TransferFunction saved = randomFunction(7);
    writeTransferFunction(dir.file("random.json"), saved, "random \"quoted\" name");
    const NamedTransferFunction loaded = readTransferFunction(dir.file("random.json"));
    EXPECT_EQ(loaded.name, "random \"quoted\" name");
    for (int i = 0; i < kTransferEntryCount; ++i) {
        for (int c = 0; c < 4; ++c) {
            // Bit-exact, not nearly equal.
            EXPECT_EQ(loaded.function.entry(i)[c], saved.entry(i)[c]) << i << " " << c;
        }
    }
    EXPECT_TRUE(loaded.function == saved);
}

TEST(TransferFunctionFile, WritesTheParaViewLayoutWithAllEntries) {
    const auto json = nlohmann::json::parse(formatTransferFunction(TransferFunction(), "ramp"));
    ASSERT_TRUE(json.is_array());
    ASSERT_EQ(json.size(), 1u);
    const auto& preset = json[0];
    EXPECT_EQ(preset["Name"], "ramp");
    EXPECT_EQ(preset["ColorSpace"], "RGB");
    ASSERT_EQ(preset["RGBPoints"].size(), 256u * 4u);
    ASSERT_EQ(preset["Points"].size(), 256u * 4u);
    EXPECT_EQ(preset["RGBPoints"][4 * 255], 255);
    EXPECT_EQ(preset["RGBPoints"][4 * 255 + 1], 1.0);
    EXPECT_EQ(preset["Points"][4 * 51 + 1], double(51.0f / 255.0f));
    EXPECT_EQ(preset["Points"][4 * 51 + 2], 0.5);
}

TEST(TransferFunctionFile, LoadsParaViewsCoolToWarmPreset) {
    // ParaView's built-in "Cool to Warm": x in [0, 1], three points, no opacity list.
    const auto loaded = readTransferFunction(fixtureFile("paraview_cool_to_warm.json"));
    EXPECT_EQ(loaded.name, "Cool to Warm");
    const auto& f = loaded.function;
    EXPECT_FLOAT_EQ(f.entry(0).r, 0.23137254902f);
    EXPECT_FLOAT_EQ(f.entry(0).g, 0.298039215686f);
    EXPECT_FLOAT_EQ(f.entry(0).b, 0.752941176471f);
    EXPECT_FLOAT_EQ(f.entry(255).r, 0.705882352941f);
    EXPECT_FLOAT_EQ(f.entry(255).g, 0.0156862745098f);
    EXPECT_FLOAT_EQ(f.entry(255).b, 0.149019607843f);
    // Entry 127 is at x = 127/255, just before the grey midpoint at 0.5: t = 254/255 on the
    // first segment.
    const double t = 254.0 / 255.0;
    EXPECT_NEAR(f.entry(127).r, 0.23137254902 + t * (0.865 - 0.23137254902), 1e-6);
    EXPECT_NEAR(f.entry(128).g, 0.865 + (1.0 / 255.0) * (0.0156862745098 - 0.865), 1e-6);
    // No "Points": alpha is the default ramp.
    EXPECT_EQ(f.entry(51).a, TransferFunction::rampEntry(51).a);
}

TEST(TransferFunctionFile, MapsAHounsfieldRangeOntoTheEntries) {
    // x spans [-1000, 3000]: entry e sits at x = -1000 + 4000 e / 255.
    const auto loaded = readTransferFunction(fixtureFile("ct_bone_hounsfield.json"));
    EXPECT_EQ(loaded.name, "CT bone (Hounsfield units)");
    const auto& f = loaded.function;
    EXPECT_EQ(f.entry(0).a, 0.0f);
    EXPECT_EQ(f.entry(255).a, 1.0f);
    // Entry 102 is at x = 600, halfway from (200, 0) to (1000, 0.8).
    EXPECT_NEAR(f.entry(102).a, 0.4f, 1e-6f);
    // Entry 63 is at x = -11.8, on the zero segment.
    EXPECT_EQ(f.entry(63).a, 0.0f);
    EXPECT_NEAR(f.entry(102).r, 102.0f / 255.0f, 1e-6f);
}

TEST(TransferFunctionFile, PicksANamedPresetFromSeveral) {
    const auto loaded = readTransferFunction(fixtureFile("ct_bone_hounsfield.json"), "Grey ramp");
    EXPECT_EQ(loaded.name, "Grey ramp");
    EXPECT_TRUE(loaded.function == TransferFunction());
}

TEST(TransferFunctionFile, SortsPointsGivenOutOfOrder) {
    const auto loaded = parseTransferFunction(
        R"([{"RGBPoints": [255, 1, 1, 1, 0, 0, 0, 0], "Points": [255, 1, 0.5, 0, 0, 0, 0.5, 0]}])",
        "test.json");
    EXPECT_TRUE(loaded.function == TransferFunction());
}

TEST(TransferFunctionFile, RefusesNonJson) {
    EXPECT_THAT(refusal("[{\"RGBPoints\": [0, 0, 0"), HasSubstr("not JSON"));
    EXPECT_THAT(refusal(""), HasSubstr("not JSON"));
}

TEST(TransferFunctionFile, RefusesANumberTooLargeForADouble) {
    // Found by the fuzzer (tests/data/fuzz-regressions): nlohmann throws out_of_range for it,
    // which once escaped as a crash instead of a refusal.
    const std::string text = voxscope::test::readFile(
        fixtureFile("fuzz-regressions/transfer_function-number-overflow.json"));
    EXPECT_THAT(refusal(text), HasSubstr("not valid JSON"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0, 1e999, 1, 1, 1]}])"),
                HasSubstr("not valid JSON"));
}

TEST(TransferFunctionFile, RefusesNaN) {
    // Python's json module writes NaN literally; it is not JSON, and not a colour either.
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, NaN, 0, 0, 1, 1, 1, 1]}])"), HasSubstr("not JSON"));
}

TEST(TransferFunctionFile, RefusesWrongTypes) {
    EXPECT_THAT(refusal(R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]})"), HasSubstr("array"));
    EXPECT_THAT(refusal("[]"), HasSubstr("array"));
    EXPECT_THAT(refusal("[42]"), HasSubstr("object"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": "red"}])"), HasSubstr("RGBPoints"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, "0", 0, 0, 1, 1, 1, 1]}])"),
                HasSubstr("finite numbers"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1], "Points": {}}])"),
                HasSubstr("Points"));
    EXPECT_THAT(refusal(R"([{"Name": "no colours"}])"), HasSubstr("RGBPoints"));
}

TEST(TransferFunctionFile, RefusesFewerThanTwoPoints) {
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0]}])"), HasSubstr("at least 2 points"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0, 1, 1, 1]}])"), HasSubstr("7 numbers"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1], "Points": [0, 1, 0.5, 0]}])"),
                HasSubstr("Points"));
}

TEST(TransferFunctionFile, RefusesValuesOutsideTheUnitInterval) {
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0, 1, 1.5, 1, 1]}])"), HasSubstr("[0, 1]"));
    EXPECT_THAT(refusal(R"([{"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1], "Points": [0, -0.1, 0.5, 0,
                            1, 1, 0.5, 0]}])"),
                HasSubstr("[0, 1]"));
}

TEST(TransferFunctionFile, RefusesPointsWithoutARange) {
    EXPECT_THAT(refusal(R"([{"RGBPoints": [3, 0, 0, 0, 3, 1, 1, 1]}])"), HasSubstr("range"));
}

TEST(TransferFunctionFile, RefusesAMissingNamedPreset) {
    EXPECT_THAT(refusal(R"([{"Name": "a", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]}])", "b"),
                HasSubstr("preset named 'b'"));
}

TEST(TransferFunctionFile, ARefusedFileLeavesTheCurrentFunctionAsItWas) {
    ScratchDir dir;
    const auto bad = dir.write("bad.json", "[{\"RGBPoints\": [0, 0, 0, 0, 1, 2, 2, 2]}]");
    TransferFunction current = randomFunction(3);
    const TransferFunction before = current;
    try {
        current = readTransferFunction(bad).function;
        ADD_FAILURE() << "accepted a colour of 2";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(bad.string()));
    }
    EXPECT_TRUE(current == before);
}

TEST(TransferFunctionFile, NamesAMissingFile) {
    ScratchDir dir;
    const auto missing = dir.file("missing.json");
    try {
        readTransferFunction(missing);
        ADD_FAILURE() << "read a missing file";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(missing.string()));
    }
}

TEST(TransferFunctionFile, AFailedSaveThrowsAndLeavesNoTemporaryFile) {
    ScratchDir dir;
    EXPECT_THROW(
        writeTransferFunction(dir.file("missing-folder") / "x.json", TransferFunction(), "new"),
        InputError);
    // A folder in the way of the final rename makes the save fail after the temporary file was
    // written (this works as root too, where a read-only folder would not stop the write).
    std::filesystem::create_directory(dir.file("occupied.json"));
    EXPECT_THROW(writeTransferFunction(dir.file("occupied.json"), TransferFunction(), "new"),
                 InputError);
    EXPECT_TRUE(std::filesystem::is_directory(dir.file("occupied.json")));
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir.file(""))) {
        names.push_back(entry.path().filename().string());
    }
    EXPECT_EQ(names, std::vector<std::string>{"occupied.json"});
}

}  // namespace
}  // namespace voxscope::core
