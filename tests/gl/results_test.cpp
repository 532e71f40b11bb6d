// Every picture in results/ is re-rendered from its committed transfer function and options
// (results/results.json) and compared with the committed results/NAME.png, so a change that
// alters the pictures is noticed. Skipped when ../shared/data is absent.
//
// Bound: the committed images come from Mesa's llvmpipe, which CI uses too; there the renders are
// deterministic, so no RGB byte may differ by more than 1. On any other OpenGL driver (a real
// GPU filters textures with its own fixed-point weights, like the CPU reference's 56-66 dB
// against llvmpipe) the bound is a PSNR of 45 dB. Raising one alpha point of lobster.json from
// 0.35 to 0.45 costs 48 dB, so only the strict llvmpipe bound catches an edit that small.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_main.h"
#include "core/base/image.h"
#include "image_compare.h"
#include "render/headless_context.h"

namespace voxscope {
namespace {

const std::filesystem::path kResults = std::filesystem::path(VOXSCOPE_SOURCE_DIR) / "results";

nlohmann::json manifest() {
    std::ifstream in(kResults / "results.json");
    return nlohmann::json::parse(in);
}

class ResultsPicture : public testing::TestWithParam<std::string> {};

TEST_P(ResultsPicture, RerendersAsCommitted) {
    const std::string name = GetParam();
    nlohmann::json entry;
    for (const auto& e : manifest()) {
        if (e["name"] == name) {
            entry = e;
        }
    }
    ASSERT_FALSE(entry.is_null());
    const auto volume =
        std::filesystem::path(VOXSCOPE_DATA_DIR) / entry["volume"].get<std::string>();
    if (!std::filesystem::exists(volume)) {
        GTEST_SKIP() << "real data not found at " << volume;
    }
    const auto output =
        std::filesystem::path(testing::TempDir()) / ("voxscope-results-" + name + ".png");
    std::vector<std::string> args{"render", volume.string(), "-o", output.string()};
    bool nextIsFile = false;
    for (const auto& option : entry["render_options"]) {
        const std::string text = option.get<std::string>();
        args.push_back(nextIsFile ? (kResults / text).string()
                                  : text);  // --tf is results/-relative
        nextIsFile = text == "--tf";
    }
    std::ostringstream out, err;
    ASSERT_EQ(cli::runCli(args, out, err), 0) << err.str();
    const core::Image rendered = core::readPng(output);
    const core::Image committed = core::readPng(kResults / (name + ".png"));
    std::filesystem::remove(output);
    ASSERT_EQ(rendered.width, committed.width);
    ASSERT_EQ(rendered.height, committed.height);
    const double decibels = test::psnr(rendered, committed);
    const int largest = test::maxByteDifference(rendered, committed);
    std::printf("results/%s.png: %.1f dB, largest difference %d/255\n", name.c_str(), decibels,
                largest);
    const bool llvmpipe =
        render::HeadlessContext().renderer().find("llvmpipe") != std::string::npos;
    if (llvmpipe ? largest > 1 : decibels < 45.0) {
        ADD_FAILURE() << "PSNR " << decibels << " dB, largest difference " << largest
                      << "/255; images in "
                      << test::writeComparison("results-" + name, rendered, committed);
    }
}

INSTANTIATE_TEST_SUITE_P(Results, ResultsPicture,
                         testing::Values("lobster", "head", "tooth", "cthead16", "aneurism",
                                         "mr-b0dwi", "cthead16-iso", "cthead16-clip",
                                         "pancreas16-minip"));

TEST(ResultsManifest, ListsEveryCommittedPicture) {
    std::vector<std::string> names;
    for (const auto& e : manifest()) {
        names.push_back(e["name"]);
        for (const char* suffix : {".json", ".png", "-app.png", ".scene.json"}) {
            EXPECT_TRUE(std::filesystem::exists(kResults / (e["name"].get<std::string>() + suffix)))
                << e["name"] << suffix;
        }
    }
    EXPECT_EQ(names, (std::vector<std::string>{"lobster", "head", "tooth", "cthead16", "aneurism",
                                               "mr-b0dwi", "cthead16-iso", "cthead16-clip",
                                               "pancreas16-minip"}));
}

}  // namespace
}  // namespace voxscope
