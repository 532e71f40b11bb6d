#include "core/volume/phantom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/input_error.h"
#include "core/io/volume_source.h"

namespace voxscope::core {
namespace {

// On a 21^3 grid over [-1, 1] voxel i has its centre at (2i + 1) / 21 - 1: voxel 10 is at 0,
// voxel 17 at 0.667.
TEST(SheppLogan, PublishedDensitiesAtHandPickedPoints) {
    const Volume volume = makeSheppLogan(21);
    EXPECT_EQ(volume.type(), VoxelType::UInt16);
    EXPECT_EQ(volume.dims(), glm::ivec3(21));
    // The centre lies in the skull (1) and the brain (-0.98) only: 0.02.
    EXPECT_EQ(volume.at(10, 10, 10), 20);
    // x = 0.667 is inside the skull's semi-axis 0.69 but outside the brain's 0.6624: bone.
    EXPECT_EQ(volume.at(17, 10, 10), 1000);
    // A corner is outside the head.
    EXPECT_EQ(volume.at(0, 0, 0), 0);
    EXPECT_EQ(volume.valueRange().max, 1000);
    EXPECT_EQ(volume.valueRange().min, 0);
}

TEST(SheppLogan, ModifiedContrastHasTheBrainAt0Point2) {
    const Volume volume = makeSheppLogan(21, SheppLoganContrast::Modified);
    EXPECT_EQ(volume.at(10, 10, 10), 200);
    EXPECT_EQ(volume.at(17, 10, 10), 1000);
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
