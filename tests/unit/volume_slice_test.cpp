// Slices (`voxscope slice`): pixels equal the voxels through window and level on a
// ramp a person can work out and on a real file, the patient planes in the radiological
// convention for one scan stored four ways, and the command line's refusals.
#include "core/volume/volume_slice.h"
#include "core/cpu/slice_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <sstream>
#include <string>

#include "cli_run.h"
#include "core/base/input_error.h"
#include "core/io/volume_source.h"
#include "orientation_scan.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;

// 5 x 4 x 3 voxels, spacing 1, 2, 3 mm, value i + 10 j + 100 k: any voxel's value at a glance.
Volume rampVolume() {
    Volume volume({5, 4, 3}, {1.0f, 2.0f, 3.0f}, VoxelType::UInt16);
    for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 5; ++i) {
                volume.voxels16()[volume.index(i, j, k)] = std::uint16_t(i + 10 * j + 100 * k);
            }
        }
    }
    volume.updateValueRange();
    return volume;
}

float valueAt(const SlicePlane& plane, const std::vector<float>& values, int column, int row) {
    return values[std::size_t(row) * std::size_t(plane.width) + std::size_t(column)];
}

TEST(VolumeSlice, AVoxelPlaneIsTheVoxelsAsStored) {
    const Volume volume = rampVolume();
    const SlicePlane plane = slicePlane(volume, SliceAxis::K, {2, {}, {}});
    EXPECT_EQ(plane.width, 5);
    EXPECT_EQ(plane.height, 4);
    EXPECT_EQ(plane.count, 3);
    EXPECT_DOUBLE_EQ(plane.position, 6.0);  // k = 2, 3 mm apart
    const std::vector<float> values = sampleSlice(volume, plane);
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 5; ++column) {
            EXPECT_EQ(valueAt(plane, values, column, row), float(column + 10 * row + 200));
        }
    }
    // The j plane: i across, k down.
    const SlicePlane j = slicePlane(volume, SliceAxis::J, {1, {}, {}});
    EXPECT_EQ(j.width, 5);
    EXPECT_EQ(j.height, 3);
    EXPECT_EQ(valueAt(j, sampleSlice(volume, j), 3, 2), 3.0f + 10.0f + 200.0f);
}

// A raw file's axes stand for L, P, S: the axial plane is the k plane resampled at the smallest
// spacing (1 mm), so rows fall between the 2 mm voxel rows and interpolate them.
TEST(VolumeSlice, ThePlaneThroughAPointIsTheNearestSlice) {
    const Volume volume = rampVolume();  // raw: voxel (i, j, k) at (i, 2 j, 3 k) mm
    const glm::dvec3 patient = patientAtVoxel(volume, {3.0, 1.0, 2.0});
    EXPECT_EQ(patient, glm::dvec3(3.0, 2.0, 6.0));
    EXPECT_EQ(voxelAtPatient(volume, patient), glm::dvec3(3.0, 1.0, 2.0));
    EXPECT_EQ(slicePlaneThrough(volume, SliceAxis::K, patient).index, 2);
    EXPECT_EQ(slicePlaneThrough(volume, SliceAxis::J, patient).index, 1);
    EXPECT_EQ(slicePlaneThrough(volume, SliceAxis::I, patient).index, 3);
    // 4.4 mm along S is nearest to k = 1 (3 mm); beyond the volume, the last slice.
    EXPECT_EQ(slicePlaneThrough(volume, SliceAxis::Axial, {0.0, 0.0, 4.4}).index, 1);
    EXPECT_EQ(slicePlaneThrough(volume, SliceAxis::Axial, {0.0, 0.0, 40.0}).index, 2);
    // The point lies on the k plane's pixel (3, 1), and that pixel is at the point.
    const SlicePlane k = slicePlaneThrough(volume, SliceAxis::K, patient);
    EXPECT_EQ(pixelAtPatient(k, patient), glm::dvec2(3.0, 1.0));
    EXPECT_EQ(patientAtPixel(k, {3.0, 1.0}), patient);
    // Local space: the box is [-extent / 2, extent / 2], voxel 0's centre half a voxel in.
    const glm::dvec3 extent(volume.normalizedExtent());  // 5 x 8 x 9 mm: 5/9, 8/9, 1
    EXPECT_NEAR(localAtVoxel(volume, {-0.5, -0.5, -0.5}).z, -0.5 * extent.z, 1e-12);
    EXPECT_NEAR(localAtVoxel(volume, {4.5, 3.5, 2.5}).x, 0.5 * extent.x, 1e-12);
    const glm::dvec3 back = voxelAtLocal(volume, localAtVoxel(volume, {3.0, 1.0, 2.0}));
    EXPECT_NEAR(glm::distance(back, glm::dvec3(3.0, 1.0, 2.0)), 0.0, 1e-9);
}

TEST(VolumeSlice, AnAxialSliceResamplesAtTheSmallestSpacing) {
    const Volume volume = rampVolume();
    const SlicePlane plane = slicePlane(volume, SliceAxis::Axial, {1, {}, {}});
    EXPECT_EQ(plane.width, 5);   // x: 0 to 4 mm
    EXPECT_EQ(plane.height, 7);  // y: 0 to 6 mm at 1 mm
    const std::vector<float> values = sampleSlice(volume, plane);
    EXPECT_EQ(valueAt(plane, values, 2, 0), 102.0f);
    EXPECT_EQ(valueAt(plane, values, 2, 1), 107.0f);  // half way from j = 0 to j = 1
    EXPECT_EQ(valueAt(plane, values, 2, 6), 132.0f);
}

TEST(VolumeSlice, GreyIsTheValueThroughWindowAndLevel) {
    const Volume volume = rampVolume();
    const SlicePlane plane = slicePlane(volume, SliceAxis::K, {1, {}, {}});
    const std::vector<float> values = sampleSlice(volume, plane);
    // Default: the window covers [min, max] = [0, 234].
    const WindowLevel whole = defaultWindowLevel(volume);
    EXPECT_DOUBLE_EQ(whole.width, 234.0);
    EXPECT_DOUBLE_EQ(whole.level, 117.0);
    EXPECT_FLOAT_EQ(sliceImage(volume, plane, values, whole).at(3, 2).r, 123.0f / 234.0f);
    // Width 20 about 120: 110 is black, 120 mid grey, 130 and above white.
    const Image narrow = sliceImage(volume, plane, values, {20.0, 120.0});
    EXPECT_EQ(narrow.at(0, 1).r, 0.0f);        // 110
    EXPECT_EQ(narrow.at(0, 2).r, 0.5f);        // 120
    EXPECT_EQ(narrow.at(0, 3).r, 1.0f);        // 130
    EXPECT_FLOAT_EQ(narrow.at(4, 1).r, 0.2f);  // 114
    EXPECT_EQ(narrow.at(4, 1).a, 1.0f);
}

// A fitted size letterboxes: the sagittal plane of the ramp (y 0..6 mm across, z 0..6 down)
// in a 40 x 20 image leaves black beside the volume.
TEST(VolumeSlice, TheRobustWindowLeavesOutTheExtremeVoxels) {
    Volume volume({10, 10, 10}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
    Histogram histogram;
    histogram.domain = {0.0f, 255.0f};  // bin i is value i
    // 1000 voxels: 10 at 0, 985 at 20 and 5 bright outliers at 250. 0.5 % (5 voxels) is
    // reached at 0, 99.5 % (995) at 20: the window [0, 20] leaves the outliers out.
    histogram.counts[0] = 10;
    histogram.counts[20] = 985;
    histogram.counts[250] = 5;
    EXPECT_EQ(robustWindowLevel(volume, histogram), (WindowLevel{20.0, 10.0}));
    // Data units apply: value = -1024 + 2 x stored.
    volume.setUnits({-1024.0, 2.0});
    EXPECT_EQ(robustWindowLevel(volume, histogram), (WindowLevel{40.0, -1004.0}));
    // One bin holding almost every voxel: the volume's whole range instead.
    histogram.counts = {};
    histogram.counts[20] = 1000;
    volume.voxels8()[0] = 200;
    volume.updateValueRange();
    EXPECT_EQ(robustWindowLevel(volume, histogram), defaultWindowLevel(volume));
}

TEST(VolumeSlice, PixelsOutsideTheVolumeAreBlack) {
    const Volume volume = rampVolume();
    const SlicePlane plane = slicePlane(volume, SliceAxis::Sagittal, {{}, {}, glm::ivec2(40, 20)});
    EXPECT_EQ(plane.width, 40);
    const std::vector<float> values = sampleSlice(volume, plane);
    EXPECT_TRUE(std::isnan(valueAt(plane, values, 0, 10)));
    EXPECT_FALSE(std::isnan(valueAt(plane, values, 20, 10)));
    const Image image = sliceImage(volume, plane, values, defaultWindowLevel(volume));
    EXPECT_EQ(image.at(0, 10), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

TEST(VolumeSlice, AnIndexOrPositionOutsideTheVolumeIsRefused) {
    const Volume volume = rampVolume();
    EXPECT_THROW(slicePlane(volume, SliceAxis::K, {3, {}, {}}), InputError);
    EXPECT_THROW(slicePlane(volume, SliceAxis::Axial, {{}, 9.0, {}}), InputError);
    EXPECT_EQ(slicePlane(volume, SliceAxis::Axial, {{}, 4.0, {}}).index, 1);  // nearest: 3 mm
    EXPECT_EQ(slicePlane(volume, SliceAxis::Axial).index, 1);                 // the middle
}

// The scan of orientation_scan.h marks its Right-Anterior-Superior corner. Whichever way it is
// stored, each patient plane through the corner shows it at the top left: axial (anterior up,
// the patient's right on the image left), coronal (superior up, right on the left) and
// sagittal (superior up, anterior on the left).
TEST(VolumeSlice, PatientPlanesShowTheMarkedCornerTopLeftInEveryStorage) {
    test::ScratchDir dir;
    for (const auto& path : test::orientation::writeAllStorages(dir)) {
        SCOPED_TRACE(path.filename().string());
        const Volume volume = openVolume(path.string());
        struct Case {
            SliceAxis axis;
            bool lastSlice;  // the corner's slice: superior (axial), or the first (A, R)
        };
        for (const Case c : {Case{SliceAxis::Axial, true}, Case{SliceAxis::Coronal, false},
                             Case{SliceAxis::Sagittal, false}}) {
            SCOPED_TRACE(sliceAxisName(c.axis));
            const SlicePlane probe = slicePlane(volume, c.axis);
            const SlicePlane plane =
                slicePlane(volume, c.axis, {c.lastSlice ? probe.count - 1 : 0, {}, {}});
            const std::vector<float> values = sampleSlice(volume, plane);
            const auto data = [&](int column, int row) {
                return volume.units().value(valueAt(plane, values, column, row));
            };
            EXPECT_DOUBLE_EQ(data(0, 0), 250.0);
            EXPECT_DOUBLE_EQ(data(plane.width - 1, 0), 50.0);
            EXPECT_DOUBLE_EQ(data(0, plane.height - 1), 50.0);
            EXPECT_DOUBLE_EQ(data(plane.width - 1, plane.height - 1), 50.0);
        }
    }
}

// A real file whose axes are the patient's and whose in-plane spacing is the smallest: every
// axial pixel is a voxel, exactly.
TEST(VolumeSlice, AxialPixelsOfARealFileAreItsVoxels) {
    const auto path = test::realDataFile("formats/metaimage/brainsmall.mha");
    VOXSCOPE_REQUIRE_DATA(path);
    const Volume volume = openVolume(path.string());
    const SlicePlane plane = slicePlane(volume, SliceAxis::Axial, {40, {}, {}});
    ASSERT_EQ(plane.width, volume.dims().x);
    ASSERT_EQ(plane.height, volume.dims().y);
    const std::vector<float> values = sampleSlice(volume, plane);
    int differing = 0;
    for (int row = 0; row < plane.height; ++row) {
        for (int column = 0; column < plane.width; ++column) {
            differing += valueAt(plane, values, column, row) != float(volume.at(column, row, 40));
        }
    }
    EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace voxscope::core

namespace voxscope::cli {
namespace {

using testing::HasSubstr;

test::CliRun run(const std::vector<std::string>& args) { return test::runCommandLine(args); }

TEST(CliSlice, WritesTheSliceAtItsNaturalSizeOrTheOneAsked) {
    test::ScratchDir dir;
    const auto png = dir.file("slice.png");
    test::CliRun result =
        run({"slice", "phantom:shepp-logan:32", "-o", png.string(), "--axis", "k"});
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(core::readPng(png).width, 32);
    result = run({"slice", "phantom:shepp-logan:32", "-o", png.string(), "--axis", "coronal",
                  "--size", "50x40", "--window", "400", "--level", "200"});
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(core::readPng(png).width, 50);
    EXPECT_EQ(core::readPng(png).height, 40);
}

// A 4^3 8-bit raw volume of value 100 everywhere and a preset from blue at x = 0 to red at
// x = 200: where 100 lands on the preset says which range the slice used.
struct ConstantSliceFiles {
    test::ScratchDir dir;
    std::string volume =
        dir.write("hundred.raw", "4 4 4\n1 1 1\n" + std::string(64, '\x64')).string();
    std::string preset =
        dir.write("blue-red.json", R"([{"Name": "br", "RGBPoints": [0, 0, 0, 1, 200, 1, 0, 0]}])")
            .string();
    std::string png = dir.file("slice.png").string();
};

float redOfSlice(const ConstantSliceFiles& files, std::vector<std::string> extra) {
    std::vector<std::string> all{"slice",  files.volume, "-o",   files.png,
                                 "--axis", "k",          "--tf", files.preset};
    all.insert(all.end(), extra.begin(), extra.end());
    const test::CliRun result = run(all);
    EXPECT_EQ(result.status, 0) << result.err;
    return float(core::readPng(files.png).at(1, 1).r);
}

TEST(CliSlice, TfRangeMapsThePresetAsRenderDoes) {
    const ConstantSliceFiles files;
    // Stretched onto an 8-bit file's default 0..255: 100 is x = 100 / 255 * 200, red 0.392.
    EXPECT_NEAR(redOfSlice(files, {}), 100.0f / 255.0f, 1.0f / 255.0f);
    // `file`: the preset's x are data units, 100 is half way from 0 to 200.
    EXPECT_NEAR(redOfSlice(files, {"--tf-range", "file"}), 0.5f, 1.0f / 255.0f);
    // 0..400: the preset stretched onto it, 100 a quarter of the way.
    EXPECT_NEAR(redOfSlice(files, {"--tf-range", "0,400"}), 0.25f, 1.0f / 255.0f);
}

TEST(CliSlice, TfRangeWithoutTfOrMalformedIsRefused) {
    const ConstantSliceFiles files;
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"--tf-range", "0,400"},                        // no --tf: the slice is grey
             {"--tf", files.preset, "--tf-range", "400,0"},  // LO above HI
             {"--tf", "auto", "--tf-range", "file"}}) {      // auto has no x values
        std::vector<std::string> all{"slice", files.volume, "-o", files.png, "--axis", "k"};
        all.insert(all.end(), args.begin(), args.end());
        const test::CliRun result = run(all);
        EXPECT_EQ(result.status, 1) << args.back();
        EXPECT_THAT(result.err, HasSubstr("--tf-range")) << result.err;
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    }
}

TEST(CliSlice, BadOptionsAreOneLineNamingTheProblem) {
    test::ScratchDir dir;
    const auto png = dir.file("slice.png").string();
    for (const auto& [args, expected] :
         std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"--axis", "oblique"}, "--axis"},
             {{"--axis", "k", "--index", "32"}, "index"},
             {{"--axis", "k", "--window", "0"}, "--window"},
             {{"--axis", "k", "--size", "0x3"}, "--size"},
         }) {
        std::vector<std::string> all{"slice", "phantom:shepp-logan:32", "-o", png};
        all.insert(all.end(), args.begin(), args.end());
        const test::CliRun result = run(all);
        EXPECT_EQ(result.status, 1) << expected;
        EXPECT_THAT(result.err, HasSubstr(expected)) << result.err;
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    }
}

}  // namespace
}  // namespace voxscope::cli
