#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include "core/view_camera.h"
#include "render/headless_context.h"
#include "render/offscreen_target.h"

namespace voxscope::render {
namespace {

constexpr float kOneStep = 1.0f / 255.0f;

core::Image drawScene(const core::Scene& scene, const core::ViewCamera& camera,
                      core::NodeId selected, int size) {
    const HeadlessContext context;
    const OffscreenTarget target(size, size);
    target.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const SceneRenderer renderer;
    renderer.draw(scene, camera.viewMatrix(), camera.projectionMatrix(1.0f),
                  camera.kind != core::ViewKind::Perspective, selected);
    return target.readColour();
}

TEST(SceneRenderer, LightsAFaceThatLooksAtTheEyeWithFullPhong) {
    core::Scene scene;
    const core::NodeId cube = scene.add(core::NodeKind::Cube, "cube");
    core::Material& m = scene.node(cube).material;
    m.colour = {0.5f, 0.2f, 0.1f};
    // Head-on the normal is the light direction: colour (ambient + diffuse) + specular.
    const core::Image image =
        drawScene(scene, core::ViewCamera::standard(core::ViewKind::Front), core::kNoNode, 33);
    const glm::vec4 centre = image.at(16, 16);
    EXPECT_NEAR(centre.r, 0.5f * (m.ambient + m.diffuse) + m.specular, kOneStep);
    EXPECT_NEAR(centre.g, 0.2f * (m.ambient + m.diffuse) + m.specular, kOneStep);
    EXPECT_NEAR(centre.b, 0.1f * (m.ambient + m.diffuse) + m.specular, kOneStep);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));  // the clear colour
}

TEST(SceneRenderer, NearerShapesHideFartherOnesAndTheSelectionIsOutlined) {
    core::Scene scene;
    core::Transform front;
    front.translation = {0.0f, 0.0f, 1.0f};
    const core::NodeId sphere = scene.add(core::NodeKind::Sphere, "sphere", core::kNoNode, front);
    scene.node(sphere).material.colour = {0.0f, 1.0f, 0.0f};
    core::Transform back;
    back.scale = glm::vec3(2.0f);
    const core::NodeId cube = scene.add(core::NodeKind::Cube, "cube", core::kNoNode, back);
    scene.node(cube).material.colour = {0.0f, 0.0f, 1.0f};
    auto camera = core::ViewCamera::standard(core::ViewKind::Front);
    camera.orbit.orthoHeight = 3.0f;  // 16 pixels per unit: the cube spans pixels 8 to 40
    const core::Image plain = drawScene(scene, camera, core::kNoNode, 48);
    // The sphere is in front at the centre: green there, blue cube around it.
    EXPECT_GT(plain.at(24, 24).g, 0.5f);
    EXPECT_LT(plain.at(24, 24).b, 0.35f);
    EXPECT_GT(plain.at(24, 10).b, 0.5f);
    // Selected, the cube gets orange edges; none of its pixels were orange before.
    const core::Image outlined = drawScene(scene, camera, cube, 48);
    const auto isOrange = [](glm::vec4 p) {
        return p.r > 0.9f && p.g > 0.4f && p.g < 0.7f && p.b < 0.2f;
    };
    int orangeBefore = 0, orangeAfter = 0;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
        orangeBefore += isOrange(plain.pixels[i]);
        orangeAfter += isOrange(outlined.pixels[i]);
    }
    EXPECT_EQ(orangeBefore, 0);
    EXPECT_GT(orangeAfter, 40);
}

}  // namespace
}  // namespace voxscope::render
