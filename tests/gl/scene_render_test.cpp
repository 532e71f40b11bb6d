// `voxscope render --scene S.json` (contracts section 6): the scene's perspective view, drawn
// through the same frame source as `render FILE`, so that a scene of one volume gives the
// picture of that volume with the same camera and function.
//
// Bound: 40 dB, the GL tests' bound for two renderers of one picture. The scene's camera goes
// through ViewCamera (the application's 3D view) and render FILE's through OrbitCamera; both
// look at the same point from the same eye, so the rays differ by float rounding at most.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.h"
#include "core/base/image.h"
#include "core/io/scene_io.h"
#include "core/scene/still_frame.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "test_files.h"

namespace voxscope {
namespace {

using test::ScratchDir;

const std::filesystem::path kResults = std::filesystem::path(VOXSCOPE_SOURCE_DIR) / "results";
constexpr double kSamePictureDb = 40.0;

core::Image renderToPng(std::vector<std::string> args, const std::filesystem::path& png) {
    args.insert(args.begin(), "render");
    args.insert(args.end(), {"-o", png.string()});
    const test::CliRun run = test::runCommandLine(args);
    EXPECT_EQ(run.status, 0) << run.err;
    return run.status == 0 ? core::readPng(png) : core::Image();
}

void expectSamePicture(const std::string& name, const core::Image& scene,
                       const core::Image& volume) {
    ASSERT_EQ(scene.width, volume.width);
    ASSERT_EQ(scene.height, volume.height);
    const double decibels = test::psnr(scene, volume);
    std::printf("%s: --scene against FILE %.1f dB\n", name.c_str(), decibels);
    EXPECT_GE(decibels, kSamePictureDb)
        << "images in " << test::writeComparison(name, scene, volume);
}

// A scene of the Shepp-Logan phantom seen from azimuth 50, elevation 10, optionally with a red
// cube (no specular light) in front of the volume on +Z; written as the
// application saves it.
std::filesystem::path writePhantomScene(const ScratchDir& dir, bool withCube) {
    core::SceneFileContents document;
    const core::Volume phantom = core::makeSheppLogan(32, core::SheppLoganContrast::Modified);
    core::NodeId node = core::kNoNode;
    document.scene = core::volumeAloneScene(phantom, node);
    if (withCube) {
        core::Transform placed;
        placed.translation = {0.0f, 0.0f, 0.9f};
        placed.scale = glm::vec3(0.2f);
        const core::NodeId cube =
            document.scene.add(core::NodeKind::Cube, "cube", core::kNoNode, placed);
        document.scene.node(cube).material.colour = {1.0f, 0.0f, 0.0f};
        document.scene.node(cube).material.specular = 0.0f;
    }
    core::ViewCamera camera = core::ViewCamera::standard(core::ViewKind::Perspective);
    camera.orbit = core::OrbitCamera{};  // render's defaults: distance 3.2, fov 30
    camera.orbit.azimuthDeg = 50.0f;
    camera.orbit.elevationDeg = 10.0f;
    document.views = {camera};
    core::VolumeState state;
    state.source = "phantom:shepp-logan-modified:32";
    document.volume = state;
    const std::filesystem::path path = dir.file(withCube ? "cube.scene.json" : "alone.scene.json");
    core::writeScene(path, document);
    return path;
}

// Every results/ scene against `render` of its volume with its committed options (the same
// camera, function and settings), smaller: results/results.json lists both.
TEST(SceneRender, EveryResultsSceneIsThePictureOfItsVolume) {
    std::ifstream in(kResults / "results.json");
    for (const nlohmann::json& entry : nlohmann::json::parse(in)) {
        const std::string name = entry["name"];
        const auto volume =
            std::filesystem::path(VOXSCOPE_DATA_DIR) / entry["volume"].get<std::string>();
        if (!std::filesystem::exists(volume)) {
            GTEST_SKIP() << "real data not found at " << volume;
        }
        std::vector<std::string> options{volume.string()};
        const std::vector<std::string> committed = entry["render_options"];
        for (std::size_t i = 0; i < committed.size(); ++i) {
            if (committed[i] == "--size") {
                ++i;  // the committed 512x512, drawn smaller here
            } else {
                options.push_back(committed[i] == "--tf" ? committed[i]
                                  : i > 0 && committed[i - 1] == "--tf"
                                      ? (kResults / committed[i]).string()
                                      : committed[i]);
            }
        }
        options.insert(options.end(), {"--size", "128x128"});
        ScratchDir dir;
        const core::Image file = renderToPng(options, dir.file("file.png"));
        const core::Image scene = renderToPng(
            {"--scene", (kResults / (name + ".scene.json")).string(), "--size", "128x128"},
            dir.file("scene.png"));
        expectSamePicture("scene-" + name, scene, file);
    }
}

TEST(SceneRender, APhantomSceneIsThePictureOfItsVolumeOnEveryRenderer) {
    ScratchDir dir;
    const std::string scenePath = writePhantomScene(dir, false).string();
    for (const char* renderer : {"gpu", "cpu", "reference"}) {
        const core::Image scene =
            renderToPng({"--scene", scenePath, "--size", "64x64", "--renderer", renderer},
                        dir.file("scene.png"));
        const core::Image file =
            renderToPng({"phantom:shepp-logan-modified:32", "--azimuth", "50", "--elevation", "10",
                         "--size", "64x64", "--renderer", renderer},
                        dir.file("file.png"));
        expectSamePicture(std::string("scene-phantom-") + renderer, scene, file);
    }
}

TEST(SceneRender, CameraOptionsOverrideTheScenesCamera) {
    ScratchDir dir;
    const std::string scenePath = writePhantomScene(dir, false).string();
    const core::Image scene = renderToPng(
        {"--scene", scenePath, "--size", "64x64", "--azimuth", "-20", "--distance", "2.5"},
        dir.file("scene.png"));
    // The elevation stays the scene's 10 degrees.
    const core::Image file =
        renderToPng({"phantom:shepp-logan-modified:32", "--azimuth", "-20", "--elevation", "10",
                     "--distance", "2.5", "--size", "64x64"},
                    dir.file("file.png"));
    expectSamePicture("scene-override", scene, file);
}

TEST(SceneRender, LookOptionsReplaceTheScenesFunction) {
    ScratchDir dir;
    const std::string scenePath = writePhantomScene(dir, false).string();
    const core::Image ramp =
        renderToPng({"--scene", scenePath, "--size", "64x64"}, dir.file("ramp.png"));
    const core::Image scene = renderToPng({"--scene", scenePath, "--size", "64x64", "--tf", "auto"},
                                          dir.file("scene.png"));
    const core::Image file = renderToPng({"phantom:shepp-logan-modified:32", "--azimuth", "50",
                                          "--elevation", "10", "--size", "64x64", "--tf", "auto"},
                                         dir.file("file.png"));
    expectSamePicture("scene-auto", scene, file);
    // The scene's own function (the ramp) is another picture.
    EXPECT_LT(test::psnr(scene, ramp), 30.0);
}

TEST(SceneRender, TheScenesPrimitivesStandInFrontOfTheVolume) {
    ScratchDir dir;
    const std::string scenePath = writePhantomScene(dir, true).string();
    // Head-on from +Z: the cube at z = 0.9 hides the volume's centre. Red, with no specular
    // light: the centre pixel has red and nothing else.
    for (const char* renderer : {"gpu", "cpu"}) {
        const core::Image scene = renderToPng({"--scene", scenePath, "--size", "63x63", "--azimuth",
                                               "0", "--elevation", "0", "--renderer", renderer},
                                              dir.file("cube.png"));
        ASSERT_EQ(scene.width, 63);
        const glm::vec4 centre = scene.at(31, 31);
        EXPECT_GT(centre.r, 0.1f) << renderer;
        EXPECT_EQ(core::toByte(centre.g), 0) << renderer;
        EXPECT_EQ(core::toByte(centre.b), 0) << renderer;
    }
}

TEST(SceneRender, RefusesNeitherOrBothAFileAndAScene) {
    const test::CliRun neither = test::runCommandLine({"render", "-o", "/nonexistent/out.png"});
    EXPECT_EQ(neither.status, 1);
    EXPECT_EQ(neither.err,
              "voxscope: render: expected a volume FILE or --scene S.json, found neither\n");
    const test::CliRun both = test::runCommandLine(
        {"render", "phantom:shepp-logan:8", "--scene", "x.json", "-o", "/nonexistent/out.png"});
    EXPECT_EQ(both.status, 1);
    EXPECT_EQ(both.err, "voxscope: render: expected a volume FILE or --scene S.json, found both\n");
}

}  // namespace
}  // namespace voxscope
