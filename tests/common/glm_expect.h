#pragma once

// GoogleTest checks for glm vectors.
#include <gtest/gtest.h>

#include <glm/vec3.hpp>

namespace voxscope::test {

inline void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

}  // namespace voxscope::test
