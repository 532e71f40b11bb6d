// --tf auto and --tf FILE.xml --preset NAME in render and bench (contracts section 5).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_main.h"
#include "cli/render_command.h"
#include "cli_run.h"
#include "core/base/image.h"
#include "core/volume/phantom.h"
#include "test_files.h"

namespace voxscope::cli {
namespace {

using testing::HasSubstr;
using voxscope::test::ScratchDir;

using test::CliRun;

CliRun run(const std::vector<std::string>& args) { return test::runCommandLine(args); }

// A 16^3 raw file, 16-bit: `outside` everywhere but an 8^3 cube of `inside` in the middle.
std::filesystem::path writeCubeVolume(const ScratchDir& dir, std::uint16_t outside,
                                      std::uint16_t inside) {
    std::string bytes = "16 16 16\n1 1 1\n";
    for (int z = 0; z < 16; ++z) {
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 16; ++x) {
                const bool in = x >= 4 && x < 12 && y >= 4 && y < 12 && z >= 4 && z < 12;
                const std::uint16_t value = in ? inside : outside;
                bytes.push_back(char(value & 0xff));
                bytes.push_back(char(value >> 8));
            }
        }
    }
    return dir.write("cube.raw", bytes);
}

// The centre and corner pixels of an unshaded, orthographic, head-on CPU render.
std::pair<glm::vec4, glm::vec4> renderCentreAndCorner(const ScratchDir& dir,
                                                      const std::filesystem::path& volume,
                                                      std::vector<std::string> tfOptions) {
    const auto png = dir.file("out.png");
    std::vector<std::string> args = {
        "render",       volume.string(), "-o",  png.string(), "--renderer", "cpu",         "--size",
        "32x32",        "--shading",     "off", "--azimuth",  "0",          "--elevation", "0",
        "--projection", "orthographic"};
    args.insert(args.end(), tfOptions.begin(), tfOptions.end());
    const CliRun result = run(args);
    EXPECT_EQ(result.status, 0) << result.err;
    const core::Image image = core::readPng(png);
    return {image.at(16, 16), image.at(0, 0)};
}

TEST(CliTransfer, AutoShowsACubeInWarmColoursOverATransparentBackground) {
    ScratchDir dir;
    const auto volume = writeCubeVolume(dir, 100, 900);
    const auto [centre, corner] = renderCentreAndCorner(dir, volume, {"--tf", "auto"});
    EXPECT_EQ(corner, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_GT(centre.r, 0.5f);
    // The automatic colours run from red to a warm white; the default ramp is grey.
    EXPECT_GT(centre.r, centre.b);
    const auto [rampCentre, rampCorner] = renderCentreAndCorner(dir, volume, {});
    EXPECT_EQ(rampCentre.r, rampCentre.b);
}

// Two presets, both red: opacity steps from 0 to 1 at data value 1150 (between the
// cube's 1000 and 1200) in "shown", at 1250 (above both) in "hidden". Read in data units, the
// cube shows only with "shown"; stretched over the volume's range, as a ParaView file is, it
// would show with both.
constexpr std::string_view kPresets = R"(<?xml version="1.0" encoding="utf-8"?>
<MRML>
  <VolumeProperty name="shown" shade="0" ambient="0.3" scalarOpacity="4 1150 0 1151 1" colorTransfer="8 0 1 0 0 1151 1 0 0"/>
  <VolumeProperty name="hidden" shade="1" scalarOpacity="4 1250 0 1251 1" colorTransfer="8 0 1 0 0 1151 1 0 0"/>
</MRML>
)";

TEST(CliTransfer, ASlicerPresetIsReadInDataUnits) {
    ScratchDir dir;
    const auto volume = writeCubeVolume(dir, 1000, 1200);
    const auto presets = dir.write("presets.xml", kPresets);
    const auto [shown, shownCorner] =
        renderCentreAndCorner(dir, volume, {"--tf", presets.string(), "--preset", "shown"});
    EXPECT_EQ(shownCorner, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_GT(shown.r, 0.9f);  // 8 voxels of opacity 1, red
    EXPECT_EQ(shown.b, 0.0f);
    const auto [hidden, hiddenCorner] =
        renderCentreAndCorner(dir, volume, {"--tf", presets.string(), "--preset", "hidden"});
    EXPECT_EQ(hidden, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

// bench reports whether it shaded.
bool benchShades(const std::filesystem::path& volume, std::vector<std::string> options) {
    std::vector<std::string> args = {"bench",  volume.string(), "--renderer", "cpu",
                                     "--size", "8x8",           "--frames",   "1"};
    args.insert(args.end(), options.begin(), options.end());
    const CliRun result = run(args);
    EXPECT_EQ(result.status, 0) << result.err;
    return result.status == 0 && nlohmann::json::parse(result.out)["shading"].get<bool>();
}

TEST(CliTransfer, APresetsShadingAppliesUnlessTheCommandLineSaysOtherwise) {
    ScratchDir dir;
    const auto volume = writeCubeVolume(dir, 1000, 1200);
    const std::string presets = dir.write("presets.xml", kPresets).string();
    EXPECT_FALSE(benchShades(volume, {"--tf", presets, "--preset", "shown"}));  // shade="0"
    EXPECT_TRUE(benchShades(volume, {"--tf", presets, "--preset", "hidden"}));  // shade="1"
    EXPECT_TRUE(benchShades(volume, {"--tf", presets, "--preset", "shown", "--shading", "on"}));
    EXPECT_FALSE(benchShades(volume, {"--tf", presets, "--preset", "hidden", "--shading", "off"}));
    // Without a preset the default stays: shaded.
    EXPECT_TRUE(benchShades(volume, {}));
}

TEST(CliTransfer, APresetsPhongValuesGoIntoTheJob) {
    ScratchDir dir;
    RenderOptions options;
    options.transferFunctionFile = dir.write("presets.xml", kPresets).string();
    options.preset = "shown";  // ambient 0.3, the rest vtkVolumeProperty's defaults
    RenderJob job = makeRenderJob(options);
    job.settings.phong = {.ambient = 0.9f, .diffuse = 0.9f, .specular = 0.9f, .shininess = 90.0f};
    loadTransferFunction(options, core::makeMarschnerLobb(8), job);
    EXPECT_FLOAT_EQ(job.settings.phong.ambient, 0.3f);
    EXPECT_FLOAT_EQ(job.settings.phong.diffuse, 0.7f);
    EXPECT_FLOAT_EQ(job.settings.phong.specular, 0.2f);
    EXPECT_FLOAT_EQ(job.settings.phong.shininess, 10.0f);
    EXPECT_FALSE(job.settings.shading);  // shade="0"
}

// "shown" with a gradient opacity of 0 at every magnitude: nothing shows unless the command
// line switches it off.
constexpr std::string_view kGatedPreset = R"(<?xml version="1.0" encoding="utf-8"?>
<MRML>
  <VolumeProperty name="gated" shade="0" scalarOpacity="4 1150 0 1151 1" colorTransfer="8 0 1 0 0 1151 1 0 0" gradientOpacity="4 0 0 1000 0"/>
</MRML>
)";

TEST(CliTransfer, APresetsGradientOpacityAppliesUnlessSwitchedOff) {
    ScratchDir dir;
    const auto volume = writeCubeVolume(dir, 1000, 1200);
    const std::string presets = dir.write("gated.xml", kGatedPreset).string();
    const auto [gated, gatedCorner] = renderCentreAndCorner(dir, volume, {"--tf", presets});
    EXPECT_EQ(gated, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const auto [off, offCorner] =
        renderCentreAndCorner(dir, volume, {"--tf", presets, "--gradient-opacity", "off"});
    EXPECT_GT(off.r, 0.9f);  // as "shown" draws it
    // bench says which it rendered.
    const auto gradientOpacity = [&](std::vector<std::string> options) {
        std::vector<std::string> args = {"bench",  volume.string(), "--renderer", "cpu",
                                         "--size", "8x8",           "--frames",   "1"};
        args.insert(args.end(), options.begin(), options.end());
        const CliRun result = run(args);
        EXPECT_EQ(result.status, 0) << result.err;
        return result.status == 0 &&
               nlohmann::json::parse(result.out)["gradient_opacity"].get<bool>();
    };
    EXPECT_TRUE(gradientOpacity({"--tf", presets}));
    EXPECT_FALSE(gradientOpacity({"--tf", presets, "--gradient-opacity", "off"}));
    EXPECT_FALSE(gradientOpacity({"--tf", presets, "--mode", "mip"}));  // DVR only
    EXPECT_FALSE(gradientOpacity({}));
    const CliRun bad = run({"render", volume.string(), "-o", dir.file("x.png").string(),
                            "--gradient-opacity", "maybe"});
    EXPECT_EQ(bad.status, 1);
    EXPECT_THAT(bad.err, HasSubstr("--gradient-opacity"));
}

TEST(CliTransfer, BadPresetChoicesAreOneLineSayingWhatThereIs) {
    ScratchDir dir;
    const auto volume = writeCubeVolume(dir, 1000, 1200);
    const std::string presets = dir.write("presets.xml", kPresets).string();
    const std::string out = dir.file("out.png").string();
    const CliRun unknown = run({"render", volume.string(), "-o", out, "--renderer", "cpu", "--tf",
                                presets, "--preset", "CT-Bone"});
    EXPECT_EQ(unknown.status, 1);
    EXPECT_THAT(unknown.err, HasSubstr("presets.xml"));
    EXPECT_THAT(unknown.err, HasSubstr("shown, hidden"));
    EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
    for (const std::vector<std::string>& tf :
         {std::vector<std::string>{}, std::vector<std::string>{"--tf", "auto"}}) {
        std::vector<std::string> args = {"render",     volume.string(), "-o",       out,
                                         "--renderer", "cpu",           "--preset", "shown"};
        args.insert(args.end(), tf.begin(), tf.end());
        const CliRun orphan = run(args);
        EXPECT_EQ(orphan.status, 1);
        EXPECT_THAT(orphan.err, HasSubstr("--preset"));
    }
}

}  // namespace
}  // namespace voxscope::cli
