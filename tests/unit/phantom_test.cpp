#include "core/volume/phantom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/input_error.h"
#include "core/io/volume_source.h"

namespace voxscope::core {
namespace {

// On a 64^3 grid voxel i has its centre at (2i + 1) / 64 - 1: voxel 32 is at 0.016, more than
// a voxel (0.031) from every surface but the skull's and the brain's, which hold it.
TEST(SheppLogan, PublishedDensitiesAtHandPickedPoints) {
    const Volume volume = makeSheppLogan(64);
    EXPECT_EQ(volume.type(), VoxelType::UInt16);
    EXPECT_EQ(volume.dims(), glm::ivec3(64));
    // The centre lies in the skull (1) and the brain (-0.98) only: 0.02.
    EXPECT_EQ(volume.at(32, 32, 32), 20);
    // A corner is outside the head.
    EXPECT_EQ(volume.at(0, 0, 0), 0);
    EXPECT_EQ(volume.valueRange().min, 0);
}

TEST(SheppLogan, ModifiedContrastHasTheBrainAt0Point2) {
    const Volume volume = makeSheppLogan(64, SheppLoganContrast::Modified);
    EXPECT_EQ(volume.at(32, 32, 32), 200);
}

// Made once: two seconds at 256^3 (twenty under the sanitizers).
const Volume& fineSheppLogan() {
    static const Volume volume = makeSheppLogan(256);
    return volume;
}

// The skull runs from x = 0.6624 (the brain's surface) to 0.69. At 256^3 (voxels of 0.0078)
// voxel 214 (x = 0.676) is more than a voxel from both surfaces, so it is bone alone.
TEST(SheppLogan, AVoxelWellInsideTheSkullIsBone) {
    const Volume& volume = fineSheppLogan();
    EXPECT_EQ(volume.at(214, 128, 128), 1000);
    EXPECT_EQ(volume.valueRange().max, 1000);
}

// Across a surface the value ramps over two voxels instead of stepping: along +x through the
// skull's outer surface (x = 0.69) voxel values fall from 1000 to 0 with one or two between.
TEST(SheppLogan, SurfacesRampOverTwoVoxels) {
    const Volume& volume = fineSheppLogan();
    int between = 0;
    for (int x = 214; x < 256; ++x) {
        const int value = volume.at(x, 128, 128);
        between += value > 0 && value < 1000;
        if (x > 214) {
            EXPECT_LE(value, volume.at(x - 1, 128, 128)) << "x = " << x;  // falls outward
        }
    }
    EXPECT_GE(between, 1);
    EXPECT_LE(between, 2);
}

TEST(SheppLogan, IsSymmetricInZAboutTheCentreWhereNoEllipsoidIsOffset) {
    // Ellipsoids 1 to 4 are centred on z = 0 and rotate about z only, so they are symmetric in
    // z; the others lie far from the column x = 0, y = -0.476 (voxel 5), which is symmetric.
    const Volume volume = makeSheppLogan(21);
    for (int z = 0; z < 21; ++z) {
        EXPECT_EQ(volume.at(10, 5, z), volume.at(10, 5, 20 - z)) << "z = " << z;
    }
}

TEST(MarschnerLobb, MatchesTheFormulaAtTheCentreAndOnTheAxis) {
    const Volume volume = makeMarschnerLobb(41);
    EXPECT_EQ(volume.type(), VoxelType::UInt8);
    // Centre (0, 0, 0): r = 0, rho_r = cos(12 pi) = 1, rho = (1 - 0 + 0.25 * 2) / 2.5 = 0.6.
    EXPECT_EQ(volume.at(20, 20, 20), 153);
    // Voxel 40 has its centre at z = 81/41 - 1 = 1 - 1/41; on the axis rho_r = 1 still.
    const double z = 1.0 - 1.0 / 41.0;
    const double rho = (1.0 - std::sin(std::numbers::pi * z / 2.0) + 0.5) / 2.5;
    EXPECT_EQ(volume.at(20, 20, 40), std::lround(255.0 * rho));
}

TEST(VolumeSource, ParsesPhantomNamesAndSizes) {
    EXPECT_EQ(openVolume("phantom:shepp-logan").dims(), glm::ivec3(128));
    EXPECT_EQ(openVolume("phantom:shepp-logan:32").dims(), glm::ivec3(32));
    EXPECT_EQ(openVolume("phantom:marschner-lobb").dims(), glm::ivec3(41));
    EXPECT_EQ(openVolume("phantom:marschner-lobb:8").dims(), glm::ivec3(8));
    EXPECT_EQ(volumeSourceFormat("phantom:marschner-lobb"), "phantom");
    EXPECT_EQ(volumeSourceFormat("head.raw"), "raw");
}

TEST(VolumeSource, RefusesUnknownPhantomsAndBadSizes) {
    EXPECT_THROW(openVolume("phantom:teapot"), InputError);
    EXPECT_THROW(openVolume("phantom:shepp-logan:1"), InputError);
    EXPECT_THROW(openVolume("phantom:shepp-logan:513"), InputError);
    EXPECT_THROW(openVolume("phantom:shepp-logan:12x"), InputError);
    EXPECT_THROW(openVolume("phantom:shepp-logan:"), InputError);
}

}  // namespace
}  // namespace voxscope::core
