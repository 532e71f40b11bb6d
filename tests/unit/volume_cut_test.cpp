// The crop box and the clip plane: spans worked out by hand, the silhouettes of a
// cropped and a clipped cube on both CPU renderers, skipping on equal to skipping off with
// cuts in every mode, and the cuts through scene files and the command line.
#include "core/scene/volume_cut.h"

#include <gtest/gtest.h>

#include "cli/render_options.h"
#include "core/base/input_error.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/io/scene_io.h"
#include "core/volume/brick_grid.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

// Along -z through the middle of a unit box: in at z = 0.5 (t = 1.5), out at -0.5 (t = 2.5).
const Ray kDownZ{{0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, -1.0f}};

TEST(VolumeCut, TheWholeBoxUncutIsTheSlabTest) {
    const glm::vec2 span = cutSpan(kDownZ, glm::vec3(1.0f), {}, {});
    EXPECT_FLOAT_EQ(span.x, 1.5f);
    EXPECT_FLOAT_EQ(span.y, 2.5f);
}

TEST(VolumeCut, ACropKeepsItsFractionsOfTheBox) {
    // z from 0.25 to 0.75 of an extent 0.8 deep: local z from -0.2 to 0.2.
    const CropBox crop{{0.0f, 0.0f, 0.25f}, {1.0f, 1.0f, 0.75f}};
    const glm::vec2 span = cutSpan(kDownZ, {1.0f, 1.0f, 0.8f}, crop, {});
    EXPECT_FLOAT_EQ(span.x, 1.8f);
    EXPECT_FLOAT_EQ(span.y, 2.2f);
    // x cropped to 0.6..1: the ray at x = 0 misses.
    const CropBox side{{0.6f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}};
    const glm::vec2 missed = cutSpan(kDownZ, glm::vec3(1.0f), side, {});
    EXPECT_GE(missed.x, missed.y);
}

TEST(VolumeCut, AClipPlaneKeepsOneHalfSpace) {
    // Keep z >= 0.1: the ray enters at 0.5 and leaves at 0.1 (t = 1.9).
    ClipPlane clip{true, {0.0f, 0.0f, 1.0f}, 0.1f};
    glm::vec2 span = cutSpan(kDownZ, glm::vec3(1.0f), {}, clip);
    EXPECT_FLOAT_EQ(span.x, 1.5f);
    EXPECT_FLOAT_EQ(span.y, 1.9f);
    // The other side: from 0.1 down to the back face.
    span = cutSpan(kDownZ, glm::vec3(1.0f), {}, clip.flipped());
    EXPECT_FLOAT_EQ(span.x, 1.9f);
    EXPECT_FLOAT_EQ(span.y, 2.5f);
    // A plane the ray runs along: all of it on the kept side, or none.
    const ClipPlane alongKept{true, {1.0f, 0.0f, 0.0f}, -0.1f};
    span = cutSpan(kDownZ, glm::vec3(1.0f), {}, alongKept);
    EXPECT_FLOAT_EQ(span.y - span.x, 1.0f);
    span = cutSpan(kDownZ, glm::vec3(1.0f), {}, alongKept.flipped());
    EXPECT_GE(span.x, span.y);
    // Switched off, it cuts nothing.
    clip.enabled = false;
    EXPECT_FLOAT_EQ(cutSpan(kDownZ, glm::vec3(1.0f), {}, clip).y, 2.5f);
}

// A 60-pixel head-on orthographic picture of an opaque 32^3 cube: the box spans x and y from
// -0.5 to 0.5 of the 1.5 visible, so columns and rows 10 to 49.
constexpr int kPicture = 60;

struct Pictures {
    Image reference, fast;
};

Pictures cubePictures(const RenderSettings& settings) {
    const Volume cube = test::constantVolume(glm::ivec3(32), 200);
    const TransferFunction opaque = test::constantFunction({1.0f, 1.0f, 1.0f, 1.0f});
    const BrickGrid bricks(cube);
    VolumeScene scene{cube, opaque, defaultValueDomain(cube)};
    scene.bricks = &bricks;
    return {renderCpu(scene, test::headOn(), settings, kPicture, kPicture),
            renderFast(scene, test::headOn(), settings, kPicture, kPicture)};
}

void expectBounds(const Image& image, int left, int top, int right, int bottom) {
    const test::PixelBounds bounds = test::opaqueBounds(image);
    EXPECT_EQ(bounds.left, left);
    EXPECT_EQ(bounds.top, top);
    EXPECT_EQ(bounds.right, right);
    EXPECT_EQ(bounds.bottom, bottom);
}

// What the views' handles drag: a face's centre, the face moved and held short of its
// opposite, and the clip plane's anchor on the plane.
TEST(VolumeCut, CropFaceHandlesAndTheClipAnchor) {
    const glm::vec3 extent(1.0f, 0.5f, 0.25f);
    const CropBox crop{{0.2f, 0.0f, 0.5f}, {0.8f, 1.0f, 1.0f}};
    // Face 3: y high, at y = (1 - 0.5) * 0.5; centred on x and z: x (0.5 - 0.5), z 0.75.
    const glm::vec3 centre = cropFaceCentre(extent, crop, 3);
    EXPECT_FLOAT_EQ(centre.x, 0.0f);
    EXPECT_FLOAT_EQ(centre.y, 0.25f);
    EXPECT_FLOAT_EQ(centre.z, (0.75f - 0.5f) * 0.25f);
    EXPECT_FLOAT_EQ(cropFaceCentre(extent, crop, 0).x, (0.2f - 0.5f) * 1.0f);
    EXPECT_EQ(movedCropFace(crop, 0, 0.3f).low.x, 0.3f);
    EXPECT_EQ(movedCropFace(crop, 0, 0.95f).low.x, 0.8f - kMinCropWidth);  // stops short
    EXPECT_EQ(movedCropFace(crop, 0, -0.5f).low.x, 0.0f);
    EXPECT_EQ(movedCropFace(crop, 5, 0.1f).high.z, 0.5f + kMinCropWidth);
    EXPECT_EQ(movedCropFace(crop, 5, 1.7f).high.z, 1.0f);
    EXPECT_TRUE(movedCropFace(crop, 4, 2.0f).isValid());
    const ClipPlane clip{true, {0.0f, 2.0f, 0.0f}, 0.5f};  // y >= 0.25
    const glm::vec3 anchor = clipPlaneAnchor(clip);
    EXPECT_FLOAT_EQ(glm::dot(clip.normal, anchor), clip.distance);
    EXPECT_FLOAT_EQ(anchor.y, 0.25f);
}

TEST(VolumeCut, TheSilhouetteOfACroppedCube) {
    RenderSettings settings = test::unshaded();
    expectBounds(cubePictures(settings).reference, 10, 10, 49, 49);
    // x 0..0.5 keeps local x -0.5..0 (columns 10 to 29); y 0.25..1 keeps y -0.25..0.5, the
    // top three quarters (rows 10 to 39, +y at the top).
    settings.crop = {{0.0f, 0.25f, 0.0f}, {0.5f, 1.0f, 1.0f}};
    const Pictures cropped = cubePictures(settings);
    expectBounds(cropped.reference, 10, 10, 29, 39);
    EXPECT_EQ(cropped.fast.pixels, cropped.reference.pixels);
}

TEST(VolumeCut, TheSilhouetteOfAClippedCube) {
    RenderSettings settings = test::unshaded();
    // Keep x >= 0.25: columns whose centres lie right of it, 40 to 49.
    settings.clip = {true, {1.0f, 0.0f, 0.0f}, 0.25f};
    const Pictures clipped = cubePictures(settings);
    expectBounds(clipped.reference, 40, 10, 49, 49);
    EXPECT_EQ(clipped.fast.pixels, clipped.reference.pixels);
    // A plane facing the camera beyond the box's front face keeps nothing.
    settings.clip = {true, {0.0f, 0.0f, 1.0f}, 0.6f};
    EXPECT_EQ(test::opaqueBounds(cubePictures(settings).reference).right, -1);
}

TEST(VolumeCut, SkippingOnIsSkippingOffWithCutsInEveryMode) {
    const Volume volume = makeSheppLogan(48, SheppLoganContrast::Modified);
    const BrickGrid bricks(volume);
    const TransferFunction function = test::faintRamp();
    for (const RenderMode mode :
         {RenderMode::DirectVolumeRendering, RenderMode::MaximumIntensityProjection,
          RenderMode::MinimumIntensityProjection, RenderMode::AverageIntensityProjection,
          RenderMode::Isosurface}) {
        RenderSettings settings;
        settings.mode = mode;
        settings.isoValue = 300.0f;  // through the phantom's brain (200) and skull (blurred 1000)
        settings.crop = {{0.1f, 0.0f, 0.2f}, {0.9f, 0.7f, 1.0f}};
        settings.clip = {true, glm::normalize(glm::vec3(1.0f, -0.5f, 0.3f)), -0.05f};
        VolumeScene scene{volume, function, defaultValueDomain(volume)};
        const Image plain = renderCpu(scene, OrbitCamera(), settings, 40, 40);
        const Image plainFast = renderFast(scene, OrbitCamera(), settings, 40, 40);
        scene.bricks = &bricks;
        EXPECT_EQ(renderCpu(scene, OrbitCamera(), settings, 40, 40).pixels, plain.pixels)
            << renderModeName(mode);
        EXPECT_EQ(renderFast(scene, OrbitCamera(), settings, 40, 40).pixels, plainFast.pixels)
            << renderModeName(mode);
        EXPECT_GE(test::psnr(plainFast, plain), 40.0) << renderModeName(mode);
    }
}

TEST(VolumeCut, SceneFilesKeepTheCutsAndTheSeries) {
    SceneFileContents document;
    document.scene.add(NodeKind::Volume, "v");
    VolumeState state;
    state.source = "phantom:shepp-logan:16";
    state.settings.crop = {{0.1f, 0.2f, 0.3f}, {0.9f, 0.8f, 0.7f}};
    state.settings.clip = {true, {0.0f, 0.6f, 0.8f}, -0.125f};
    state.series = "1.2.826.0.1.3680043.2.1125.2";  // and the DICOM series chosen
    document.volume = state;
    const SceneFileContents read = parseScene(formatScene(document), "cut.scene.json");
    ASSERT_TRUE(read.volume);
    EXPECT_EQ(read.volume->settings.crop, state.settings.crop);
    EXPECT_EQ(read.volume->settings.clip, state.settings.clip);
    EXPECT_EQ(read.volume->series, state.series);
    // A scene without a series (every scene before it) reads as the largest series.
    state.series.clear();
    document.volume = state;
    EXPECT_EQ(formatScene(document).find("series"), std::string::npos);
}

TEST(VolumeCut, TheCommandLineTakesCropAndClip) {
    cli::RenderOptions options;
    options.crop = "0,0.5,0.25,1,0,1";
    options.clip = "1,0,0,0.25";
    const cli::RenderJob job = cli::makeRenderJob(options);
    EXPECT_EQ(job.settings.crop, (CropBox{{0.0f, 0.25f, 0.0f}, {0.5f, 1.0f, 1.0f}}));
    EXPECT_EQ(job.settings.clip, (ClipPlane{true, {1.0f, 0.0f, 0.0f}, 0.25f}));
    for (const char* bad : {"0,0.5,0,1", "0.5,0.5,0,1,0,1", "0,1.5,0,1,0,1", "a,1,0,1,0,1"}) {
        options.crop = bad;
        EXPECT_THROW(cli::makeRenderJob(options), InputError) << bad;
    }
    options.crop = "0,1,0,1,0,1";
    options.clip = "0,0,0,1";
    EXPECT_THROW(cli::makeRenderJob(options), InputError);
}

}  // namespace
}  // namespace voxscope::core
