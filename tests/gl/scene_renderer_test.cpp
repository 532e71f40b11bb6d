#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <glm/gtc/quaternion.hpp>

#include "core/cpu/cpu_rasterizer.h"
#include "core/scene/view_camera.h"
#include "image_compare.h"
#include "render/headless_context.h"
#include "render/offscreen_target.h"

namespace voxscope::render {
namespace {

constexpr float kOneStep = 1.0f / 255.0f;

core::Image drawScene(const core::Scene& scene, const core::ViewCamera& camera,
                      core::NodeId selected, int width, int height = 0,
                      glm::vec3 background = glm::vec3(0.0f)) {
    height = height > 0 ? height : width;
    const HeadlessContext context;
    const OffscreenTarget target(width, height);
    target.bind();
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const SceneRenderer renderer;
    const float aspect = float(width) / float(height);
    renderer.draw(scene, camera.viewMatrix(), camera.projectionMatrix(aspect),
                  camera.kind != core::ViewKind::Perspective, selected);
    return target.readColour();
}

// Every kind of primitive, turned and scaled, some overlapping.
core::Scene allPrimitives() {
    core::Scene scene;
    const auto place = [&](core::NodeKind kind, glm::vec3 at, glm::vec3 colour) {
        core::Transform transform;
        transform.translation = at;
        transform.rotation = glm::quat(glm::radians(glm::vec3(25.0f, 40.0f, 10.0f)));
        transform.scale = glm::vec3(0.8f, 0.6f, 0.7f);
        const core::NodeId id = scene.add(kind, core::nodeKindName(kind), core::kNoNode, transform);
        scene.node(id).material.colour = colour;
        return id;
    };
    place(core::NodeKind::Cube, {-0.8f, 0.4f, 0.0f}, {0.9f, 0.2f, 0.2f});
    place(core::NodeKind::Sphere, {-0.4f, 0.3f, 0.3f}, {0.2f, 0.9f, 0.2f});
    place(core::NodeKind::Cylinder, {0.0f, 0.4f, -0.2f}, {0.2f, 0.3f, 0.9f});
    place(core::NodeKind::Cone, {0.7f, 0.4f, 0.1f}, {0.9f, 0.8f, 0.2f});
    place(core::NodeKind::Torus, {-0.4f, -0.5f, 0.0f}, {0.8f, 0.3f, 0.8f});
    place(core::NodeKind::Plane, {0.5f, -0.5f, 0.0f}, {0.3f, 0.8f, 0.8f});
    return scene;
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

// The CPU rasterizer (the application's views without OpenGL 3.3) against the GPU's picture:
// the same pixels but for the edges of shapes, where coverage rules may differ by a pixel.
TEST(SceneRenderer, TheCpuRasterizerDrawsTheSamePicture) {
    const core::Scene scene = allPrimitives();
    const core::NodeId torus = 5;
    ASSERT_EQ(scene.node(torus).kind, core::NodeKind::Torus);
    const glm::vec3 background{0.17f, 0.18f, 0.20f};
    for (const core::ViewKind kind : {core::ViewKind::Perspective, core::ViewKind::Top}) {
        for (const core::NodeId selected : {core::kNoNode, torus}) {
            core::ViewCamera camera = core::ViewCamera::standard(kind);
            camera.frame(glm::vec3(0.0f), 1.3f);
            const int width = 240, height = 180;
            const core::Image gpu = drawScene(scene, camera, selected, width, height, background);
            const core::Image cpu =
                core::rasterizeScene(scene, camera.viewMatrix(),
                                     camera.projectionMatrix(float(width) / float(height)),
                                     kind != core::ViewKind::Perspective, selected, width, height,
                                     background)
                    .colour;
            int differing = 0;  // pixels more than 3 steps apart in some component
            for (std::size_t i = 0; i < gpu.pixels.size(); ++i) {
                for (int c = 0; c < 3; ++c) {
                    if (std::abs(int(core::toByte(gpu.pixels[i][c])) -
                                 int(core::toByte(cpu.pixels[i][c]))) > 3) {
                        ++differing;
                        break;
                    }
                }
            }
            const double share = double(differing) / double(gpu.pixels.size());
            const double decibels = test::psnr(gpu, cpu);
            std::printf("%s, %s: %.2f %% of pixels differ by more than 3 steps, PSNR %.1f dB\n",
                        core::viewKindName(kind), selected ? "torus selected" : "no selection",
                        100.0 * share, decibels);
            EXPECT_LT(share, 0.01);     // measured: at most 0.08 %
            EXPECT_GT(decibels, 35.0);  // measured: 37.8 dB or more
        }
    }
}

}  // namespace
}  // namespace voxscope::render
