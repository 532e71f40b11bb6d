// The fast CPU ray caster against its oracle, the CPU reference: the same pixels where both do
// the same arithmetic, >= 40 dB where the fast one's tables and voxel-space stepping round
// differently, and the same pixels whatever the thread count.
#include "core/cpu/fast/fast_ray_caster.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <string>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_skip_tables.h"
#include "core/cpu/fast/fast_tables.h"
#include "core/cpu/pixel_rays.h"
#include "core/io/raw_loader.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "test_files.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::ballVolume;
using voxscope::test::constantFunction;
using voxscope::test::constantVolume;
using voxscope::test::faintRamp;
using voxscope::test::gaussianBlob;
using voxscope::test::headOn;
using voxscope::test::insideCamera;
using voxscope::test::maxByteDifference;
using voxscope::test::psnr;
using voxscope::test::realDataFile;
using voxscope::test::unshaded;

// The picture bar the GL tests set for the GPU against the reference, and the issue's.
constexpr double kMinPsnr = 40.0;

// Both renderers on one scene, with the scene's bricks when skipping is on (as the CLI does).
struct Pair {
    Image fast;
    Image reference;
};

Pair renderBoth(const Volume& volume, const TransferFunction& function, const OrbitCamera& camera,
                const RenderSettings& settings, int size,
                const glm::mat4& worldFromLocal = glm::mat4(1.0f)) {
    VolumeScene scene{volume, function, defaultValueDomain(volume), worldFromLocal};
    std::optional<BrickGrid> bricks;
    if (settings.emptySpaceSkipping) {
        bricks.emplace(volume);
        scene.bricks = &*bricks;
    }
    return {renderFast(scene, camera, settings, size, size),
            renderCpu(scene, camera, settings, size, size)};
}

void expectSamePixels(const Pair& pair) {
    ASSERT_EQ(pair.fast.pixels.size(), pair.reference.pixels.size());
    EXPECT_EQ(pair.fast.pixels, pair.reference.pixels)
        << "max byte difference " << maxByteDifference(pair.fast, pair.reference);
}

void expectClose(const Pair& pair, const std::string& name) {
    const double db = psnr(pair.fast, pair.reference);
    EXPECT_GE(db, kMinPsnr) << name << ": " << db << " dB, max byte difference "
                            << maxByteDifference(pair.fast, pair.reference);
}

TEST(FastRayCaster, TransparentVolumeLeavesTheBackgroundExactly) {
    RenderSettings settings;
    settings.background = {0.2f, 0.4f, 0.6f};
    expectSamePixels(renderBoth(constantVolume({8, 8, 8}, 100),
                                constantFunction({1.0f, 1.0f, 1.0f, 0.0f}), OrbitCamera(), settings,
                                16));
}

TEST(FastRayCaster, ConstantVolumeHeadOnMatchesTheReferenceAtEveryStep) {
    const Volume volume = constantVolume({16, 16, 8}, 50);
    const TransferFunction function = constantFunction({0.8f, 0.5f, 0.25f, 0.1f});
    for (const float step : {0.25f, 0.5f, 1.0f, 2.0f}) {
        RenderSettings settings = unshaded();
        settings.stepVoxels = step;
        SCOPED_TRACE("step " + std::to_string(step));
        expectSamePixels(renderBoth(volume, function, headOn(), settings, 9));
    }
}

TEST(FastRayCaster, SingleNonZeroEntryMatchesFor8And16BitData) {
    TransferFunction function = constantFunction({0.0f, 0.0f, 0.0f, 0.0f});
    function.setEntry(255, {0.9f, 0.1f, 0.3f, 1.0f});
    expectSamePixels(renderBoth(constantVolume({8, 8, 8}, 255), function, headOn(), unshaded(), 9));
    Volume volume({8, 8, 8}, glm::vec3(1.0f), VoxelType::UInt16);
    for (std::uint16_t& voxel : volume.voxels16()) {
        voxel = 4000;
    }
    volume.updateValueRange();
    expectSamePixels(renderBoth(volume, function, headOn(), unshaded(), 9));
}

TEST(FastRayCaster, MipOfABrightBallMatchesTheReference) {
    RenderSettings settings;
    settings.mode = RenderMode::MaximumIntensityProjection;
    for (const bool skipping : {true, false}) {
        settings.emptySpaceSkipping = skipping;
        expectSamePixels(
            renderBoth(ballVolume(200, 10), TransferFunction(), headOn(), settings, 15));
    }
}

// MIP leaps over bricks no brighter than the values the function makes transparent.
TEST(FastRayCaster, MipUnderAFunctionTransparentBelowAValueMatchesTheReference) {
    TransferFunction function;
    for (int entry = 0; entry < 100; ++entry) {
        function.setEntry(entry, {0.3f, 0.6f, 0.9f, 0.0f});
    }
    RenderSettings settings;
    settings.mode = RenderMode::MaximumIntensityProjection;
    expectSamePixels(renderBoth(ballVolume(200, 10), function, headOn(), settings, 15));
    expectSamePixels(renderBoth(ballVolume(99, 10), function, headOn(), settings, 15));
    expectClose(renderBoth(makeSheppLogan(40, SheppLoganContrast::Modified), function,
                           OrbitCamera(), settings, 40),
                "shepp-logan, transparent below entry 100");
    Volume volume16 = makeSheppLogan(40, SheppLoganContrast::Original);
    expectClose(renderBoth(volume16, function, OrbitCamera(), settings, 40),
                "16-bit shepp-logan, transparent below entry 100");
}

TEST(FastRayCaster, AnisotropicSpacingAndAnInsideCameraMatchTheReference) {
    const TransferFunction opaque = constantFunction({1.0f, 1.0f, 1.0f, 1.0f});
    expectSamePixels(renderBoth(constantVolume({64, 64, 32}, 255, {1.0f, 1.0f, 2.0f}), opaque,
                                headOn(), unshaded(), 90));
    const TransferFunction faint = constantFunction({0.8f, 0.5f, 0.25f, 0.1f});
    expectSamePixels(
        renderBoth(constantVolume({16, 16, 16}, 50), faint, insideCamera(), unshaded(), 9));
}

// Every mode of the reference on phantoms with structure, where sample positions and tables
// round differently: close, not equal.
TEST(FastRayCaster, EveryModeIsWithin40DbOfTheReferenceOnPhantoms) {
    const Volume shepp = makeSheppLogan(48, SheppLoganContrast::Modified);
    const Volume lobb = makeMarschnerLobb(40);
    const TransferFunction ramp;
    OrbitCamera camera;
    camera.azimuthDeg = 37.0f;
    camera.elevationDeg = 24.0f;
    struct Case {
        std::string name;
        RenderSettings settings;
    };
    std::vector<Case> cases;
    RenderSettings s;
    cases.push_back({"shaded, precomputed gradients", s});
    s.gradients = Gradients::OnTheFly;
    cases.push_back({"shaded, gradients on the fly", s});
    s.gradientStepVoxels = 1.5f;
    cases.push_back({"shaded, on the fly, h 1.5", s});
    s = unshaded();
    cases.push_back({"unshaded", s});
    s.compositing = Compositing::BackToFront;
    cases.push_back({"unshaded back to front", s});
    s.shading = true;
    cases.push_back({"shaded back to front", s});
    s = RenderSettings();
    s.jitter = true;
    cases.push_back({"jitter", s});
    s.emptySpaceSkipping = false;
    cases.push_back({"jitter, no skipping", s});
    s = RenderSettings();
    s.mode = RenderMode::MaximumIntensityProjection;
    cases.push_back({"mip", s});
    s.jitter = true;
    cases.push_back({"mip, jitter", s});
    s = RenderSettings();
    s.phong.shininess = 7.5f;  // not a whole number: std::pow
    s.stepVoxels = 0.8f;
    s.background = {0.1f, 0.2f, 0.3f};
    cases.push_back({"shininess 7.5, step 0.8, background", s});
    for (const Case& c : cases) {
        expectClose(renderBoth(shepp, ramp, camera, c.settings, 48), "shepp-logan " + c.name);
        expectClose(renderBoth(lobb, ramp, camera, c.settings, 48), "marschner-lobb " + c.name);
    }
}

TEST(FastRayCaster, SixteenBitAndAFaintFunctionAreWithin40Db) {
    const Volume shepp16 = makeSheppLogan(40, SheppLoganContrast::Original);
    expectClose(renderBoth(shepp16, TransferFunction(), OrbitCamera(), RenderSettings(), 40),
                "16-bit shepp-logan");
    expectClose(renderBoth(gaussianBlob(), faintRamp(), OrbitCamera(), unshaded(), 40),
                "faint ramp");
}

TEST(FastRayCaster, ANodeTransformIsFollowed) {
    const Volume volume = makeSheppLogan(32, SheppLoganContrast::Modified);
    const glm::mat4 worldFromLocal{{0.0f, 0.8f, 0.0f, 0.0f},
                                   {-0.8f, 0.0f, 0.0f, 0.0f},
                                   {0.0f, 0.0f, 0.8f, 0.0f},
                                   {0.1f, 0.0f, -0.2f, 1.0f}};
    expectClose(
        renderBoth(volume, TransferFunction(), OrbitCamera(), RenderSettings(), 40, worldFromLocal),
        "rotated, scaled, moved");
}

// The fast caster draws only the pixels inside the rectangle around the (cropped) box's
// projected corners and gives the rest the background: a box cut down to a corner of the
// volume, moved off centre by the node and seen obliquely, in both projections, must still
// match the reference pixel for pixel, its edge pixels included, and cover only part of the
// picture (so that the rectangle cuts).
TEST(FastRayCaster, PixelsOutsideTheProjectedBoxAreTheBackgroundAsInTheReference) {
    const Volume volume = constantVolume({16, 16, 16}, 200);
    const TransferFunction opaque = constantFunction({0.9f, 0.6f, 0.3f, 1.0f});
    RenderSettings settings = unshaded();
    settings.background = {0.1f, 0.2f, 0.3f};
    settings.crop = {{0.5f, 0.0f, 0.25f}, {1.0f, 0.5f, 0.75f}};
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, -0.1f, 0.0f));
    OrbitCamera camera;
    camera.azimuthDeg = 33.0f;
    camera.elevationDeg = -21.0f;
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        camera.projection = projection;
        SCOPED_TRACE(projection == Projection::Perspective ? "perspective" : "orthographic");
        const Pair pair = renderBoth(volume, opaque, camera, settings, 48, moved);
        expectSamePixels(pair);
        int background = 0;
        for (int row = 0; row < 48; ++row) {
            for (int column = 0; column < 48; ++column) {
                background += pair.reference.at(column, row).a == 0.0f ? 1 : 0;
            }
        }
        EXPECT_GT(background, 48 * 48 / 2);  // the corner box covers less than half
        EXPECT_LT(background, 48 * 48);      // and something
    }
}

// Leaps over empty bricks and the lanes' skip of blocks of invisible cells must leave every
// pixel as the caster draws it without them: volumes whose sizes are no multiple of a block,
// under a function with a narrow visible band, so most occupied bricks hold transparent cells.
TEST(FastRayCaster, SkippingChangesNoPixel) {
    TransferFunction band = constantFunction({0.9f, 0.5f, 0.2f, 0.0f});
    for (int entry = 150; entry <= 160; ++entry) {
        band.setEntry(entry, {0.2f, 0.6f, 0.9f, 0.05f});  // faint: both edges show
    }
    // A 16-bit ramp of about one value per node of the fast caster's table (16 a function
    // entry) puts the ends of block ranges on every node, the band's edges among them.
    Volume ramp({41, 23, 19}, glm::vec3(1.0f), VoxelType::UInt16);
    for (int z = 0; z < 19; ++z) {
        for (int y = 0; y < 23; ++y) {
            for (int x = 0; x < 41; ++x) {
                ramp.voxels16()[ramp.index(x, y, z)] = std::uint16_t(23 * (3 * x + 2 * y + z));
            }
        }
    }
    ramp.updateValueRange();
    Volume shepp16 = makeSheppLogan(37, SheppLoganContrast::Original);
    const Volume volumes[] = {std::move(ramp), makeSheppLogan(45, SheppLoganContrast::Modified),
                              makeMarschnerLobb(39), std::move(shepp16)};
    // Rays in every octant: the front-to-back leaps read a distance map per octant.
    std::vector<OrbitCamera> cameras;
    for (const float azimuth : {-28.0f, 62.0f, 152.0f, 242.0f}) {
        for (const float elevation : {17.0f, -17.0f}) {
            OrbitCamera camera;
            camera.azimuthDeg = azimuth;
            camera.elevationDeg = elevation;
            cameras.push_back(camera);
        }
    }
    RenderSettings shaded;
    RenderSettings onTheFly;
    onTheFly.gradients = Gradients::OnTheFly;
    RenderSettings backToFront = unshaded();
    backToFront.compositing = Compositing::BackToFront;
    for (const Volume& volume : volumes) {
        const BrickGrid bricks(volume);
        for (const TransferFunction& function : {band, TransferFunction()}) {
            for (const RenderSettings& settings : {shaded, unshaded(), onTheFly, backToFront}) {
                for (const OrbitCamera& camera : cameras) {
                    VolumeScene plain{volume, function, defaultValueDomain(volume)};
                    VolumeScene skipping = plain;
                    skipping.bricks = &bricks;
                    const Image without = renderFast(plain, camera, settings, 40, 40);
                    const Image with = renderFast(skipping, camera, settings, 40, 40);
                    EXPECT_EQ(with.pixels, without.pixels)
                        << "azimuth " << camera.azimuthDeg << ", elevation " << camera.elevationDeg
                        << ": max byte difference " << maxByteDifference(with, without);
                }
            }
        }
    }
}

// The blocks' test is exact at the edges of what a function shows: constant 16-bit volumes of
// every value around both edges of a visible band, the domain making one value about one node
// of the caster's table, with skipping equal to without.
TEST(FastRayCaster, SkippingIsExactAtTheEdgesOfAVisibleBand) {
    TransferFunction band = constantFunction({0.9f, 0.5f, 0.2f, 0.0f});
    for (int entry = 100; entry <= 110; ++entry) {
        band.setEntry(entry, {0.2f, 0.6f, 0.9f, 0.3f});
    }
    const ValueDomain domain{0.0f, 4095.0f};
    // Entry e lies at value e * 4095 / 255: the band's edges near 1590 and 1782.
    for (const int edge : {1590, 1782}) {
        for (int value = edge - 40; value <= edge + 40; ++value) {
            Volume volume({8, 8, 8}, glm::vec3(1.0f), VoxelType::UInt16);
            std::fill(volume.voxels16().begin(), volume.voxels16().end(), std::uint16_t(value));
            volume.updateValueRange();
            const BrickGrid bricks(volume);
            VolumeScene plain{volume, band, domain};
            VolumeScene skipping = plain;
            skipping.bricks = &bricks;
            const Image without = renderFast(plain, headOn(), unshaded(), 4, 4);
            const Image with = renderFast(skipping, headOn(), unshaded(), 4, 4);
            EXPECT_EQ(with.pixels, without.pixels) << "value " << value;
        }
    }
}

// The leaps' tables are built once per grid and function and shared by the frames after.
TEST(FastRayCaster, SkipTablesAreSharedUntilWhatTheyHangOnChanges) {
    const Volume volume = makeSheppLogan(24, SheppLoganContrast::Modified);
    const BrickGrid bricks(volume);
    const ValueDomain domain = defaultValueDomain(volume);
    const auto tablesFor = [&](const BrickGrid& grid, const TransferFunction& function,
                               float step) {
        const StepTransferTable table(function, domain, step);
        return skipTablesFor(grid, function, domain, step, table.lanes());
    };
    const TransferFunction ramp;
    const auto first = tablesFor(bricks, ramp, 0.5f);
    EXPECT_EQ(tablesFor(bricks, ramp, 0.5f), first);
    TransferFunction other = ramp;
    other.setEntry(3, {0.0f, 0.0f, 0.0f, 0.5f});
    const auto changed = tablesFor(bricks, other, 0.5f);
    EXPECT_NE(changed, first);
    EXPECT_NE(tablesFor(bricks, ramp, 1.0f), first);
    const BrickGrid again(volume);  // the same volume's new grid: its own tables
    EXPECT_NE(tablesFor(again, ramp, 0.5f), first);
    EXPECT_EQ(changed->visibleCellBlocks.size(), bricks.cellBlockRanges().size() + 3);
}

// The caster's rays are the reference's to the bit: every pixel of odd-sized images from
// oblique cameras, both projections, a near plane far off and close.
TEST(PixelRays, AreRayThroughPixelsBitForBit) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        for (const float azimuth : {0.0f, 37.0f, -121.0f}) {
            OrbitCamera camera;
            camera.projection = projection;
            camera.azimuthDeg = azimuth;
            camera.elevationDeg = 23.0f;
            const int width = 37, height = 29;
            const glm::mat4 worldFromClip = glm::inverse(
                camera.projectionMatrix(float(width) / float(height)) * camera.viewMatrix());
            const PixelRays rays(worldFromClip, width, height);
            for (int row = 0; row < height; ++row) {
                const PixelRays::Row shared = rays.row(row);
                for (int column = 0; column < width; ++column) {
                    const Ray expected = rayThroughPixel(worldFromClip, column, row, width, height);
                    const Ray ray = shared.ray(column);
                    ASSERT_EQ(ray.origin, expected.origin) << column << " " << row;
                    ASSERT_EQ(ray.direction, expected.direction) << column << " " << row;
                }
            }
        }
    }
}

TEST(FastRayCaster, ThreadCountDoesNotChangeTheImage) {
    const Volume volume = makeSheppLogan(32, SheppLoganContrast::Modified);
    const TransferFunction ramp;
    const BrickGrid bricks(volume);
    VolumeScene scene{volume, ramp, defaultValueDomain(volume)};
    scene.bricks = &bricks;
    for (const RenderMode mode :
         {RenderMode::DirectVolumeRendering, RenderMode::MaximumIntensityProjection}) {
        RenderSettings settings;
        settings.mode = mode;
        settings.jitter = true;
        const Image one = renderFast(scene, OrbitCamera(), settings, 67, 41, 1);
        const Image two = renderFast(scene, OrbitCamera(), settings, 67, 41, 2);
        const Image five = renderFast(scene, OrbitCamera(), settings, 67, 41, 5);
        const Image all = renderFast(scene, OrbitCamera(), settings, 67, 41);
        EXPECT_EQ(one.pixels, two.pixels);
        EXPECT_EQ(one.pixels, five.pixels);
        EXPECT_EQ(one.pixels, all.pixels);
    }
}

// An opaque scene: a wall of one colour at a world depth, in front of the volume's far half.
// Face on, orthographic, the view exactly the box's face: every one of 64 x 64 rays crosses the
// unit box (1 local unit long), and at half a voxel of a 32^3 volume that is 64 samples each.
TEST(SamplesWithoutLeaps, AreEveryRaysSpanOverTheStep) {
    const Volume volume = constantVolume({32, 32, 32}, 100);
    OrbitCamera camera;
    camera.projection = Projection::Orthographic;
    camera.azimuthDeg = 0.0f;
    camera.elevationDeg = 0.0f;
    camera.orthoHeight = 1.0f;
    RenderSettings settings;
    settings.stepVoxels = 0.5f;
    EXPECT_EQ(samplesWithoutLeaps(volume, camera, settings, 64, 64), 64u * 64u * 64u);
    // Twice as tall a view: the box covers the middle half of the rows and columns.
    camera.orthoHeight = 2.0f;
    EXPECT_EQ(samplesWithoutLeaps(volume, camera, settings, 64, 64), 32u * 32u * 64u);
}

TEST(FastRayCaster, AnOpaqueLayerCutsTheRaysAsInTheReference) {
    const Volume volume = makeSheppLogan(32, SheppLoganContrast::Modified);
    const TransferFunction ramp;
    const OrbitCamera camera;
    const int size = 33;
    const glm::mat4 view = camera.viewMatrix();
    const glm::mat4 projection = camera.projectionMatrix(1.0f);
    const Image colour(size, size, glm::vec4(0.1f, 0.6f, 0.3f, 1.0f));
    std::vector<float> depth(std::size_t(size) * std::size_t(size), 1.0f);
    const glm::vec4 clip = projection * view * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    for (std::size_t i = 0; i < depth.size(); i += 2) {
        depth[i] = clip.z / clip.w * 0.5f + 0.5f;  // every other pixel: a wall through the centre
    }
    const OpaqueLayer under{colour, depth};
    const VolumeScene scene{volume, ramp, defaultValueDomain(volume)};
    for (const bool shading : {true, false}) {
        RenderSettings settings;
        settings.shading = shading;
        const Pair pair{renderFast(scene, view, projection, settings, size, size, 0, &under),
                        renderCpu(scene, view, projection, settings, size, size, 0, &under)};
        expectClose(pair, shading ? "over a scene, shaded" : "over a scene");
    }
}

// The real volumes of ../shared/data at a small size (CI has 2 cores), in MIP, DVR and shaded
// DVR, from an oblique camera.
class FastRayCasterOnRealData : public testing::TestWithParam<const char*> {};

TEST_P(FastRayCasterOnRealData, IsWithin40DbOfTheReference) {
    const auto path = realDataFile(GetParam());
    VOXSCOPE_REQUIRE_DATA(path);
    const Volume volume = loadRaw(path);
    const GradientVolume gradients(volume);
    const BrickGrid bricks(volume);
    const TransferFunction ramp;
    VolumeScene scene{volume, ramp, defaultValueDomain(volume)};
    scene.bricks = &bricks;
    scene.gradients = &gradients;
    OrbitCamera camera;
    camera.azimuthDeg = 40.0f;
    RenderSettings mip;
    mip.mode = RenderMode::MaximumIntensityProjection;
    const RenderSettings flat = unshaded();
    const RenderSettings shaded;
    for (const auto& [name, settings] :
         {std::pair{"mip", mip}, std::pair{"dvr", flat}, std::pair{"shaded dvr", shaded}}) {
        const Pair pair{renderFast(scene, camera, settings, 64, 64),
                        renderCpu(scene, camera, settings, 64, 64)};
        expectClose(pair, std::string(GetParam()) + " " + name);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryVolume, FastRayCasterOnRealData,
                         testing::Values("lobster.raw", "neghip.raw", "head.raw", "tooth.raw",
                                         "walnut16.raw", "engine.raw", "stent16.raw", "foot.raw",
                                         "bonsai.raw", "aneurism.raw", "cthead16.raw",
                                         "pancreas16.raw"),
                         [](const testing::TestParamInfo<const char*>& param) {
                             std::string name = param.param;
                             return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace voxscope::core
