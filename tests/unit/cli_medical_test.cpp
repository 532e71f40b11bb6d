// `voxscope info` on medical files: the keys contracts section 5 adds, and --series.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_main.h"
#include "cli_run.h"
#include "dicom_writer.h"
#include "test_files.h"

namespace voxscope::cli {
namespace {

using testing::HasSubstr;
using voxscope::test::realDataFile;

using test::CliRun;

CliRun run(const std::vector<std::string>& args) { return test::runCommandLine(args); }

constexpr const char* kCtSeries = "1.3.6.1.4.1.5962.1.3.1.1.20040119072730.12322";

TEST(CliMedicalInfo, SignedMetaImageInDataUnits) {
    const auto path = realDataFile("formats/metaimage/cthead-signed.mhd");
    VOXSCOPE_REQUIRE_DATA(path);
    const CliRun result = run({"info", path.string()});
    ASSERT_EQ(result.status, 0) << result.err;
    const auto info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["format"], "metaimage");
    EXPECT_EQ(info["type"], "int16");
    EXPECT_EQ(info["storage"], nlohmann::json::parse(R"({"bits": 16, "offset": -1024.0,
                                                         "scale": 1.0})"));
    EXPECT_EQ(info["min"], -1024);
    EXPECT_EQ(info["max"], 2248);
    EXPECT_EQ(info["histogram_domain"], nlohmann::json::parse("[-1024.0, 2248.0]"));
    EXPECT_EQ(info["space"], "LPS");
    EXPECT_EQ(info["origin"], nlohmann::json::parse("[0.0, 0.0, 0.0]"));
    EXPECT_EQ(info["axes"], nlohmann::json::parse("[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], "
                                                  "[0.0, 0.0, 1.0]]"));
}

TEST(CliMedicalInfo, DicomListsTheSeriesBesideTheFile) {
    const auto path = realDataFile("formats/dicom/single/CT_small.dcm");
    VOXSCOPE_REQUIRE_DATA(path);
    const CliRun result = run({"info", path.string()});
    ASSERT_EQ(result.status, 0) << result.err;
    const auto info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["format"], "dicom");
    EXPECT_EQ(info["min"], -896);
    ASSERT_EQ(info["series"].size(), 2u);  // most images first: MR_small's six, then CT_small
    EXPECT_EQ(info["series"][0]["images"], 6);
    EXPECT_EQ(info["series"][0]["modality"], "MR");
    EXPECT_EQ(info["series"][1]["uid"], kCtSeries);
    EXPECT_EQ(info["series"][1]["images"], 1);
}

TEST(CliMedicalInfo, SeriesPicksOneSeriesOfAFolder) {
    const auto folder = realDataFile("formats/dicom/single");
    VOXSCOPE_REQUIRE_DATA(folder);
    // By default the series with the most images: MR_small's six encodings of one slice,
    // which do not stack.
    const CliRun mostImages = run({"info", folder.string()});
    EXPECT_EQ(mostImages.status, 1);
    EXPECT_THAT(mostImages.err, HasSubstr("expected one image at each slice position"));
    const CliRun ct = run({"info", folder.string(), "--series", kCtSeries});
    ASSERT_EQ(ct.status, 0) << ct.err;
    const auto info = nlohmann::json::parse(ct.out);
    EXPECT_EQ(info["dims"], nlohmann::json::parse("[128, 128, 1]"));
    EXPECT_EQ(info["max"], 1167);
}

TEST(CliMedicalInfo, SeriesListsEveryStackAndUidColonStackOpensOne) {
    const test::ScratchDir dir;
    constexpr const char* kUid = "1.2.826.0.1.3680043.2.1125.60";
    for (int i = 0; i < 3; ++i) {  // three axial 2x2 images 2 mm apart
        test::DicomImage image;
        image.seriesUid = kUid;
        image.instanceUid = std::string(kUid) + "." + std::to_string(i);
        image.position = {0.0, 0.0, 2.0 * i};
        image.columns = image.rows = 2;
        image.pixels.assign(4, 1);
        test::writeDicomFile(dir.file("ax" + std::to_string(i) + ".dcm"), image);
    }
    test::DicomImage scout;  // a coronal localiser of the same series
    scout.seriesUid = kUid;
    scout.description = "scout";
    scout.columnDirection = {0.0, 0.0, -1.0};
    scout.columns = 4;
    scout.rows = 3;
    scout.pixels.assign(12, 2);
    test::writeDicomFile(dir.file("scout.dcm"), scout);

    const CliRun all = run({"info", dir.file("").string()});
    ASSERT_EQ(all.status, 0) << all.err;
    const auto series = nlohmann::json::parse(all.out)["series"];
    EXPECT_EQ(series, nlohmann::json::parse(std::string(R"([
        {"uid": ")") + kUid + R"(", "stack": 0, "description": "test series", "modality": "CT",
         "images": 3, "orientation": "axial"},
        {"uid": ")" + kUid + R"(", "stack": 1, "description": "scout", "modality": "CT",
         "images": 1, "orientation": "coronal"}])"));
    const CliRun one = run({"info", dir.file("").string(), "--series", std::string(kUid) + ":1"});
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_EQ(nlohmann::json::parse(one.out)["dims"], nlohmann::json::parse("[4, 3, 1]"));
}

TEST(CliMedicalInfo, SeriesOfANonDicomSourceIsRefused) {
    const CliRun result = run({"info", "phantom:shepp-logan:8", "--series", "1.2.3"});
    EXPECT_EQ(result.status, 1);
    EXPECT_THAT(result.err, HasSubstr("expected a DICOM file or folder for --series 1.2.3, found "
                                      "a phantom source"));
}

TEST(CliMedicalInfo, RawFilesSayTheirTypeAndIdentityStorage) {
    const CliRun result = run({"info", "phantom:marschner-lobb:8"});
    ASSERT_EQ(result.status, 0) << result.err;
    const auto info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["type"], "uint8");
    EXPECT_EQ(info["storage"]["offset"], 0.0);
    EXPECT_FALSE(info.contains("axes"));  // no orientation: section 1's placement
}

}  // namespace
}  // namespace voxscope::cli
