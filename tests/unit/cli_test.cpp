#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_main.h"
#include "cli_run.h"
#include "core/base/image.h"
#include "image_compare.h"
#include "test_files.h"

namespace voxscope::cli {
namespace {

using testing::HasSubstr;

using test::CliRun;

CliRun run(const std::vector<std::string>& args) { return test::runCommandLine(args); }

TEST(CliInfo, DescribesARawFileAsTheContractSays) {
    voxscope::test::ScratchDir dir;
    // 4 x 1 x 1 voxels, 16-bit, values 100, 200, 200, 355 (spacing 2, 1, 1).
    const auto path = dir.write("four.raw", std::string("4 1 1\n2 1 1\n") +
                                                std::string("\x64\x00\xC8\x00\xC8\x00\x63\x01", 8));
    const CliRun result = run({"info", path.string()});
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.err, "");
    const auto info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["file"], path.string());
    EXPECT_EQ(info["format"], "raw");
    EXPECT_EQ(info["dims"], nlohmann::json::parse("[4, 1, 1]"));
    EXPECT_EQ(info["spacing"], nlohmann::json::parse("[2.0, 1.0, 1.0]"));
    EXPECT_EQ(info["extent"], nlohmann::json::parse("[1.0, 0.125, 0.125]"));
    EXPECT_EQ(info["bits"], 16);
    EXPECT_EQ(info["min"], 100);
    EXPECT_EQ(info["max"], 355);
    ASSERT_EQ(info["histogram"].size(), 256u);
    // Domain [100, 355]: entry i is value 100 + i.
    EXPECT_EQ(info["histogram"][0], 1);
    EXPECT_EQ(info["histogram"][100], 2);
    EXPECT_EQ(info["histogram"][255], 1);
}

TEST(CliInfo, DescribesTheBuiltInPhantoms) {
    // At 128^3 the skull is thick enough somewhere for a voxel of bone alone (1000); on coarser
    // grids every skull voxel is partly brain or air (makeSheppLogan's partial volume).
    const CliRun sheppLogan = run({"info", "phantom:shepp-logan:128"});
    ASSERT_EQ(sheppLogan.status, 0) << sheppLogan.err;
    const auto info = nlohmann::json::parse(sheppLogan.out);
    EXPECT_EQ(info["format"], "phantom");
    EXPECT_EQ(info["dims"], nlohmann::json::parse("[128, 128, 128]"));
    EXPECT_EQ(info["bits"], 16);
    EXPECT_EQ(info["max"], 1000);
    std::uint64_t total = 0;
    for (const auto& count : info["histogram"]) {
        total += count.get<std::uint64_t>();
    }
    EXPECT_EQ(total, 128u * 128u * 128u);

    const CliRun lobb = run({"info", "phantom:marschner-lobb"});
    ASSERT_EQ(lobb.status, 0) << lobb.err;
    EXPECT_EQ(nlohmann::json::parse(lobb.out)["bits"], 8);
}

TEST(CliInfo, BadInputIsOneStderrLineAndExitStatusOne) {
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"info", "/nonexistent/volume.raw"},
             {"info", "phantom:teapot"},
             {"info"},
             {"info", "a.raw", "b.raw"},
             {"frobnicate", "--wrong"},
         }) {
        const CliRun result = run(args);
        EXPECT_EQ(result.status, 1) << args[0];
        EXPECT_EQ(result.out, "");
        EXPECT_THAT(result.err, testing::StartsWith("voxscope: "));
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    }
}

TEST(CliRender, CpuRendererWritesThePngAtTheRequestedSize) {
    voxscope::test::ScratchDir dir;
    const auto png = dir.file("phantom.png");
    const CliRun result = run({"render", "phantom:shepp-logan-modified:32", "-o", png.string(),
                               "--renderer", "cpu", "--size", "40x30", "--mode", "mip"});
    ASSERT_EQ(result.status, 0) << result.err;
    const core::Image image = core::readPng(png);
    EXPECT_EQ(image.width, 40);
    EXPECT_EQ(image.height, 30);
    // MIP without a function: grey through the window over the projected values. The centre
    // ray crosses the brain and the skull, which at 32^3 is thinner than a voxel and so
    // blurred below the skull's 1000: lighter than air, not the window's white. The corners
    // see only the background.
    const glm::vec4 centre = image.at(20, 15);
    EXPECT_GT(centre.r, 0.0f);
    EXPECT_LT(centre.r, 1.0f);
    EXPECT_EQ(centre.g, centre.r);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

// A projection without a function of the user's reads like a radiograph (contracts section 6):
// grey through a window over the projected values. The default ramp over the volume's range
// made the average nearly black (its mean brightness under 0.01 here: the mean along a ray is
// far below the skull's 1000, and the ramp's opacity darkens it again).
TEST(CliRender, AProjectionWithoutAFunctionIsGreyThroughAWindowOverWhatItShows) {
    voxscope::test::ScratchDir dir;
    for (const std::string& mode : {std::string("average"), std::string("mip")}) {
        for (const std::vector<std::string>& look :
             {std::vector<std::string>{}, std::vector<std::string>{"--tf", "auto"}}) {
            const auto png = dir.file(mode + ".png");
            std::vector<std::string> args = {"render",     "phantom:shepp-logan-modified:48",
                                             "-o",         png.string(),
                                             "--renderer", "cpu",
                                             "--size",     "64x64",
                                             "--mode",     mode};
            args.insert(args.end(), look.begin(), look.end());
            const CliRun result = run(args);
            ASSERT_EQ(result.status, 0) << result.err;
            const core::Image image = core::readPng(png);
            double sum = 0.0;
            std::vector<float> head;  // the pixels whose rays show more than the darkest value
            for (const glm::vec4& pixel : image.pixels) {
                EXPECT_EQ(pixel.g, pixel.r);
                EXPECT_EQ(pixel.b, pixel.r);
                sum += pixel.r;
                if (pixel.r > 0.0f) {
                    head.push_back(pixel.r);
                }
            }
            EXPECT_GE(sum / double(image.pixels.size()), 0.08) << mode;
            ASSERT_FALSE(head.empty()) << mode;
            std::sort(head.begin(), head.end());
            const float spread = head[head.size() * 95 / 100] - head[head.size() * 5 / 100];
            EXPECT_GE(spread, 0.25f) << mode;
        }
    }
}

// --mode iso --iso V: the Shepp-Logan phantom's skull (1000 of 1000, blurred to at most 599
// at 32^3) is crossed by the centre ray at 300 (an opaque pixel, lit grey: the ramp's colour
// at 300 of 599 is 0.5), by no ray at 600 (above the largest value: the background everywhere).
TEST(CliRender, TheIsoValueOptionChoosesTheSurface) {
    voxscope::test::ScratchDir dir;
    const auto render = [&](const std::string& iso) {
        const auto png = dir.file("iso" + iso + ".png");
        const CliRun result =
            run({"render", "phantom:shepp-logan-modified:32", "-o", png.string(), "--renderer",
                 "cpu", "--size", "40x30", "--mode", "iso", "--iso", iso});
        EXPECT_EQ(result.status, 0) << result.err;
        return core::readPng(png);
    };
    const core::Image skull = render("300");
    EXPECT_GT(skull.at(20, 15).r, 0.3f);
    EXPECT_EQ(skull.at(20, 15).g, skull.at(20, 15).r);
    const core::Image none = render("600");
    for (const glm::vec4& pixel : none.pixels) {
        ASSERT_EQ(pixel, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    }
    const CliRun bad = run({"render", "phantom:marschner-lobb:8", "-o", dir.file("x.png").string(),
                            "--mode", "iso", "--iso", "nan"});
    EXPECT_EQ(bad.status, 1);
    EXPECT_THAT(bad.err, HasSubstr("iso")) << bad.err;
}

TEST(CliRender, FastCpuAndReferenceRenderersAgreeWithin40Db) {
    voxscope::test::ScratchDir dir;
    std::vector<core::Image> images;
    for (const std::string renderer : {"cpu", "reference"}) {
        const auto png = dir.file(renderer + ".png");
        const CliRun result = run({"render", "phantom:shepp-logan-modified:32", "-o", png.string(),
                                   "--renderer", renderer, "--size", "40x30"});
        ASSERT_EQ(result.status, 0) << result.err;
        images.push_back(core::readPng(png));
    }
    EXPECT_GE(voxscope::test::psnr(images[0], images[1]), 40.0);
}

TEST(CliBench, NamesTheCpuRendererItTimed) {
    for (const std::string renderer : {"cpu", "reference"}) {
        const CliRun result = run({"bench", "phantom:marschner-lobb:16", "--renderer", renderer,
                                   "--size", "16x16", "--frames", "1"});
        ASSERT_EQ(result.status, 0) << result.err;
        const auto bench = nlohmann::json::parse(result.out);
        EXPECT_EQ(bench["renderer"], renderer);
        EXPECT_EQ(bench["pipeline"], "none");
    }
}

TEST(CliRender, BadOptionsAreOneLineNamingTheOption) {
    for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
             {"--mode", "xray"},
             {"--size", "0x10"},
             {"--size", "64"},
             {"--background", "1,2,3"},
             {"--step", "0"},
             {"--shading", "maybe"},
             {"--projection", "fisheye"},
             {"--renderer", "vulkan"},
         }) {
        const CliRun result = run({"render", "phantom:marschner-lobb:8", "-o", "/tmp/unused.png",
                                   "--renderer", "cpu", option, value});
        EXPECT_EQ(result.status, 1) << option;
        EXPECT_THAT(result.err, HasSubstr(option)) << result.err;
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    }
}

TEST(CliInfo, HelpGoesToStdoutWithStatusZero) {
    const CliRun result = run({"--help"});
    EXPECT_EQ(result.status, 0);
    EXPECT_THAT(result.out, HasSubstr("info"));
}

}  // namespace
}  // namespace voxscope::cli
