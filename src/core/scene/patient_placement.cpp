#include "core/scene/patient_placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

namespace voxscope::core {

namespace {

// Gram-Schmidt, keeping the first axis: a sheared matrix (a NIfTI sform may be one) becomes
// the nearest rotation-or-mirror that keeps axis i's direction.
glm::dmat3 orthonormalized(const glm::dmat3& axes) {
    const glm::dvec3 i = glm::normalize(axes[0]);
    const glm::dvec3 j = glm::normalize(axes[1] - glm::dot(axes[1], i) * i);
    const double handedness = glm::dot(glm::cross(i, j), axes[2]) < 0.0 ? -1.0 : 1.0;
    return glm::dmat3(i, j, handedness * glm::cross(i, j));
}

}  // namespace

glm::dmat3 worldFromLps() {
    // Columns: where LPS's x (Left), y (Posterior) and z (Superior) go in world axes.
    return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
}

Transform patientNodeTransform(const Volume& volume) {
    Transform transform;
    if (!volume.patient()) {
        return transform;
    }
    glm::dmat3 worldFromLocal = worldFromLps() * orthonormalized(volume.patient()->axes);
    if (glm::determinant(worldFromLocal) < 0.0) {
        worldFromLocal[0] = -worldFromLocal[0];  // rotation * mirror(x) = the original
        transform.scale.x = -1.0f;
    }
    transform.rotation = glm::quat_cast(glm::mat3(worldFromLocal));
    return transform;
}

std::string patientDirectionLetters(glm::vec3 worldDirection) {
    const float length = glm::length(worldDirection);
    if (!(length > 0.0f)) {
        return {};
    }
    constexpr std::array<std::array<char, 2>, 3> kLetters{{{'L', 'R'}, {'S', 'I'}, {'A', 'P'}}};
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) {
        return std::abs(worldDirection[a]) > std::abs(worldDirection[b]);
    });
    std::string letters;
    for (int axis : axes) {
        if (std::abs(worldDirection[axis]) >= 0.25f * length) {
            letters += kLetters[axis][worldDirection[axis] > 0.0f ? 0 : 1];
        }
    }
    return letters;
}

}  // namespace voxscope::core
