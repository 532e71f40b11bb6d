#include "core/scene/view_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace voxscope::core {
namespace {

// Where a world point lands in normalized device coordinates of a square view.
glm::vec2 project(const ViewCamera& camera, glm::vec3 world) {
    const glm::vec4 clip =
        camera.projectionMatrix(1.0f) * camera.viewMatrix() * glm::vec4(world, 1);
    return glm::vec2(clip) / clip.w;
}

TEST(ViewCamera, OrthographicViewsShowTheirAxes) {
    // Top: +X right, -Z up the screen. Front: +X right, +Y up. Side: -Z right, +Y up.
    const ViewCamera top = ViewCamera::standard(ViewKind::Top);
    EXPECT_GT(project(top, {1, 0, 0}).x, 0.0f);
    EXPECT_GT(project(top, {0, 0, -1}).y, 0.0f);
    const ViewCamera front = ViewCamera::standard(ViewKind::Front);
    EXPECT_GT(project(front, {1, 0, 0}).x, 0.0f);
    EXPECT_GT(project(front, {0, 1, 0}).y, 0.0f);
    const ViewCamera side = ViewCamera::standard(ViewKind::Side);
    EXPECT_GT(project(side, {0, 0, -1}).x, 0.0f);
    EXPECT_GT(project(side, {0, 1, 0}).y, 0.0f);
    // The ortho height of 4 maps y = 2 to the top edge.
    EXPECT_NEAR(project(front, {0, 2.0f, 0}).y, 1.0f, 1e-5f);
}

TEST(ViewCamera, PanMovesTheSceneWithTheMouse) {
    ViewCamera front = ViewCamera::standard(ViewKind::Front);
    const glm::vec2 before = project(front, {0, 0, 0});
    // 100 pixels right in a 400-pixel-tall view of height 4 is one world unit.
    front.panByPixels({100.0f, 0.0f}, 400.0f);
    EXPECT_NEAR(front.orbit.target.x, -1.0f, 1e-5f);
    EXPECT_GT(project(front, {0, 0, 0}).x, before.x);
    // Dragging down moves the scene down.
    front.panByPixels({0.0f, 100.0f}, 400.0f);
    EXPECT_NEAR(front.orbit.target.y, 1.0f, 1e-5f);
}

TEST(ViewCamera, ZoomAndOrbit) {
    ViewCamera top = ViewCamera::standard(ViewKind::Top);
    top.zoomBy(2.0f);
    EXPECT_FLOAT_EQ(top.orbit.orthoHeight, 2.0f);
    top.orbitBy(30, 30);  // orthographic views do not orbit
    EXPECT_EQ(top.orbit.azimuthDeg, ViewCamera::standard(ViewKind::Top).orbit.azimuthDeg);

    ViewCamera perspective = ViewCamera::standard(ViewKind::Perspective);
    perspective.zoomBy(2.0f);
    EXPECT_FLOAT_EQ(perspective.orbit.distance, 3.5f);
    perspective.orbitBy(10.0f, 100.0f);
    EXPECT_FLOAT_EQ(perspective.orbit.elevationDeg, 89.0f);  // clamped short of the pole
}

TEST(ViewCamera, FrameFitsASphere) {
    ViewCamera perspective = ViewCamera::standard(ViewKind::Perspective);
    perspective.frame({1, 2, 3}, 0.5f);
    EXPECT_EQ(perspective.orbit.target, glm::vec3(1, 2, 3));
    // The sphere's silhouette stays inside the view: its edge at half-angle asin(r / d).
    EXPECT_LT(0.5f / perspective.orbit.distance, std::sin(glm::radians(15.0f)));
    ViewCamera side = ViewCamera::standard(ViewKind::Side);
    side.frame({0, 0, 0}, 2.0f);
    EXPECT_GT(side.orbit.orthoHeight, 4.0f);
}

// In a view half as wide as tall the sphere must fit across: its silhouette's half-angle
// asin(r / d) stays inside the horizontal half-angle atan(aspect tan(fov / 2)), and an
// orthographic view's width (height x aspect) holds the diameter.
TEST(ViewCamera, FrameFitsASphereAcrossATallView) {
    const float aspect = 0.5f;
    ViewCamera perspective = ViewCamera::standard(ViewKind::Perspective);
    perspective.frame({0, 0, 0}, 1.0f, aspect);
    const float halfAcross = std::atan(aspect * std::tan(glm::radians(15.0f)));
    EXPECT_LT(std::asin(1.0f / perspective.orbit.distance), halfAcross);
    EXPECT_GT(std::asin(1.0f / perspective.orbit.distance), 0.9f * halfAcross);  // and fills it
    ViewCamera front = ViewCamera::standard(ViewKind::Front);
    front.frame({0, 0, 0}, 1.0f, aspect);
    EXPECT_GE(front.orbit.orthoHeight * aspect, 2.0f);
}

}  // namespace
}  // namespace voxscope::core
