// The GPU paths of `voxscope render` and `voxscope bench`, through the same entry point as main.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_main.h"
#include "core/base/image.h"

namespace voxscope::cli {
namespace {

TEST(CliOnGpu, RenderWritesAPngOfTheRequestedSize) {
    const auto png = std::filesystem::path(testing::TempDir()) / "voxscope-gpu-render.png";
    std::ostringstream out, err;
    const std::vector<std::string> args{"render",       "phantom:marschner-lobb:16",
                                        "-o",           png.string(),
                                        "--size",       "40x24",
                                        "--background", "0,0,1"};
    ASSERT_EQ(runCli(args, out, err), 0) << err.str();
    const core::Image image = core::readPng(png);
    EXPECT_EQ(image.width, 40);
    EXPECT_EQ(image.height, 24);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));  // background, opaque
    EXPECT_NE(image.at(20, 12), image.at(0, 0));                   // the volume
    std::filesystem::remove(png);
}

TEST(CliOnGpu, BenchPrintsTheContractsKeys) {
    std::ostringstream out, err;
    const std::vector<std::string> args{
        "bench", "phantom:marschner-lobb:16", "--frames", "3", "--size", "32x32", "--mode", "mip"};
    ASSERT_EQ(runCli(args, out, err), 0) << err.str();
    const auto result = nlohmann::json::parse(out.str());
    EXPECT_EQ(result["renderer"], "gpu");
    EXPECT_FALSE(result["gl_renderer"].get<std::string>().empty());
    EXPECT_EQ(result["size"], nlohmann::json::parse("[32, 32]"));
    EXPECT_EQ(result["mode"], "mip");
    EXPECT_EQ(result["shading"], false);
    EXPECT_EQ(result["step"], 0.5);
    EXPECT_EQ(result["frames"], 3);
    for (const char* key : {"median", "mean", "min", "max"}) {
        EXPECT_GT(result["ms_per_frame"][key].get<double>(), 0.0) << key;
    }
    EXPECT_LE(result["ms_per_frame"]["min"].get<double>(),
              result["ms_per_frame"]["max"].get<double>());
    for (const char* key : {"first_frame_ms", "load_ms", "upload_ms"}) {
        EXPECT_TRUE(result.contains(key)) << key;
    }
}

TEST(CliOnGpu, BenchRefusesAZeroFrameCount) {
    std::ostringstream out, err;
    const std::vector<std::string> args{"bench", "phantom:marschner-lobb:8", "--frames", "0"};
    EXPECT_EQ(runCli(args, out, err), 1);
    EXPECT_NE(err.str().find("--frames"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace voxscope::cli
