#include "core/scene/camera.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "glm_expect.h"

namespace voxscope::core {
namespace {

using voxscope::test::expectNear;

OrbitCamera camera(float azimuth, float elevation, Projection projection) {
    OrbitCamera c;
    c.azimuthDeg = azimuth;
    c.elevationDeg = elevation;
    c.distance = 2.0f;
    c.projection = projection;
    return c;
}

glm::mat4 worldFromClip(const OrbitCamera& c, float aspect = 1.0f) {
    return glm::inverse(c.projectionMatrix(aspect) * c.viewMatrix());
}

TEST(OrbitCamera, PositionFollowsTheContract) {
    expectNear(camera(0, 0, Projection::Perspective).position(), {0, 0, 2});
    expectNear(camera(90, 0, Projection::Perspective).position(), {2, 0, 0});
    expectNear(camera(0, 90, Projection::Perspective).position(), {0, 2, 0});
    // az 30, el 20: (sin 30 cos 20, sin 20, cos 30 cos 20) * 2.
    expectNear(camera(30, 20, Projection::Perspective).position(),
               2.0f * glm::vec3(0.5f * 0.9396926f, 0.3420201f, 0.8660254f * 0.9396926f));
}

TEST(OrbitCamera, CentrePixelRayHitsTheTargetInBothProjections) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const OrbitCamera c = camera(30, 20, projection);
        // A 2x2 image has no centre pixel; a 3x3 image's pixel (1, 1) is the centre.
        const Ray ray = rayThroughPixel(worldFromClip(c), 1, 1, 3, 3);
        expectNear(ray.direction, glm::normalize(c.target - c.position()));
        // The origin lies on the line from the eye to the target.
        const glm::vec3 toOrigin = ray.origin - c.position();
        EXPECT_NEAR(glm::length(glm::cross(toOrigin, ray.direction)), 0.0f, 1e-5f);
    }
}

TEST(OrbitCamera, ImageShowsPlusXRightAndPlusYUpFromTheFront) {
    const OrbitCamera c = camera(0, 0, Projection::Perspective);
    const Ray right = rayThroughPixel(worldFromClip(c), 9, 5, 10, 11);
    const Ray top = rayThroughPixel(worldFromClip(c), 5, 0, 11, 10);
    EXPECT_GT(right.direction.x, 0.0f);
    EXPECT_GT(top.direction.y, 0.0f);
    EXPECT_LT(right.direction.z, 0.0f);  // looking towards -Z
}

TEST(OrbitCamera, OrthographicRaysAreParallelAndSpanTheOrthoHeight) {
    OrbitCamera c = camera(0, 0, Projection::Orthographic);
    c.orthoHeight = 1.5f;
    const glm::mat4 m = worldFromClip(c);
    // Rows 0 and 99 of 100 have centres 0.495 of the height above and below the middle.
    const Ray top = rayThroughPixel(m, 50, 0, 100, 100);
    const Ray bottom = rayThroughPixel(m, 50, 99, 100, 100);
    expectNear(top.direction, {0, 0, -1});
    expectNear(bottom.direction, {0, 0, -1});
    EXPECT_NEAR(top.origin.y - bottom.origin.y, 1.5f * 0.99f, 1e-4f);
}

TEST(OrbitCamera, PerspectiveFieldOfViewIsVertical) {
    OrbitCamera c = camera(0, 0, Projection::Perspective);
    c.fovDeg = 90.0f;
    // The top edge of the image is 45 degrees up: pixel row 0 of a tall image is close to it.
    const Ray top = rayThroughPixel(worldFromClip(c, 0.5f), 0, 0, 1, 20000);
    EXPECT_NEAR(top.direction.y / -top.direction.z, 1.0f, 1e-3f);
}

}  // namespace
}  // namespace voxscope::core
