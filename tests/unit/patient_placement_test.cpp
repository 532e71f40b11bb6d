// The volume node's transform from patient geometry (contracts section 5).
#include "core/scene/patient_placement.h"

#include <gtest/gtest.h>

namespace voxscope::core {
namespace {

Volume volumeWithAxes(glm::dvec3 i, glm::dvec3 j, glm::dvec3 k) {
    Volume volume(glm::ivec3(2), glm::vec3(1.0f), VoxelType::UInt8);
    PatientPlacement placement;
    placement.axes = glm::dmat3(i, j, k);
    volume.setPatient(placement);
    return volume;
}

// Where node-local axis `local` points in world space.
glm::vec3 worldAxis(const Transform& transform, glm::vec3 local) {
    return glm::vec3(transform.matrix() * glm::vec4(local, 0.0f));
}

void expectNear(glm::vec3 actual, glm::vec3 expected) {
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(actual[a], expected[a], 1e-6f) << "component " << a;
    }
}

TEST(PatientPlacement, RawVolumesKeepTheIdentity) {
    const Volume raw(glm::ivec3(2), glm::vec3(1.0f), VoxelType::UInt8);
    EXPECT_EQ(patientNodeTransform(raw), Transform{});
}

TEST(PatientPlacement, AnAxialStackStandsUpright) {
    // LPS identity: i to the Left (+X), j Posterior (-Z), k Superior (+Y).
    const Transform t = patientNodeTransform(volumeWithAxes({1, 0, 0}, {0, 1, 0}, {0, 0, 1}));
    expectNear(worldAxis(t, {1, 0, 0}), {1, 0, 0});
    expectNear(worldAxis(t, {0, 1, 0}), {0, 0, -1});
    expectNear(worldAxis(t, {0, 0, 1}), {0, 1, 0});
    EXPECT_EQ(t.translation, glm::vec3(0.0f));  // centred on the volume's centre
}

TEST(PatientPlacement, ACoronalStackIsAlreadyInWorldAxes) {
    // KmeansTest's axes: i Left, j Superior, k Anterior (LPS -y): world's X, Y, Z.
    const Transform t = patientNodeTransform(volumeWithAxes({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));
    expectNear(worldAxis(t, {1, 0, 0}), {1, 0, 0});
    expectNear(worldAxis(t, {0, 1, 0}), {0, 1, 0});
    expectNear(worldAxis(t, {0, 0, 1}), {0, 0, 1});
}

TEST(PatientPlacement, AFlippedAxisBecomesAMirror) {
    // k to the Inferior: left-handed, so no rotation does it.
    const Transform t = patientNodeTransform(volumeWithAxes({1, 0, 0}, {0, 1, 0}, {0, 0, -1}));
    EXPECT_EQ(t.scale.x, -1.0f);
    expectNear(worldAxis(t, {1, 0, 0}), {1, 0, 0});
    expectNear(worldAxis(t, {0, 1, 0}), {0, 0, -1});
    expectNear(worldAxis(t, {0, 0, 1}), {0, -1, 0});
}

TEST(PatientPlacement, DirectionLettersFollowSectionFivesWorldAxes) {
    EXPECT_EQ(patientDirectionLetters({1, 0, 0}), "L");
    EXPECT_EQ(patientDirectionLetters({-1, 0, 0}), "R");
    EXPECT_EQ(patientDirectionLetters({0, 2, 0}), "S");
    EXPECT_EQ(patientDirectionLetters({0, -1, 0}), "I");
    EXPECT_EQ(patientDirectionLetters({0, 0, 1}), "A");
    EXPECT_EQ(patientDirectionLetters({0, 0, -1}), "P");
    // 30 degrees from Left towards Anterior: sin 30 = 0.5 of the length, past a quarter.
    EXPECT_EQ(patientDirectionLetters({0.866f, 0, 0.5f}), "LA");
    // 10 degrees: sin 10 = 0.17, so the view still says only L.
    EXPECT_EQ(patientDirectionLetters({0.985f, 0, -0.174f}), "L");
    EXPECT_EQ(patientDirectionLetters({-0.5f, 0.6f, -0.62f}), "PSR");
    EXPECT_EQ(patientDirectionLetters({0, 0, 0}), "");
}

}  // namespace
}  // namespace voxscope::core
