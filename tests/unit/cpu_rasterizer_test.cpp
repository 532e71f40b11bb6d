// The CPU rasterizer on scenes whose pictures a person can work out: which pixels a cube covers
// seen face-on in an orthographic view, the colour mesh.frag gives a face turned to the eye,
// which of two overlapping shapes is in front, the outline of the selection.
#include "core/cpu/cpu_rasterizer.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "core/scene/view_camera.h"

namespace voxscope::core {
namespace {

constexpr int kSize = 100;
constexpr glm::vec3 kBackground{0.1f, 0.2f, 0.3f};

// The front view (looking along -z) showing [-1, 1] in x and y on a 100 x 100 image, so a pixel
// is 0.02 wide and pixel column c has its centre at x = -1 + 0.02 (c + 0.5).
ViewCamera frontView() {
    ViewCamera camera = ViewCamera::standard(ViewKind::Front);
    camera.orbit.orthoHeight = 2.0f;
    return camera;
}

RasterFrame draw(const Scene& scene, const ViewCamera& camera, NodeId selected = kNoNode) {
    return rasterizeScene(scene, camera.viewMatrix(), camera.projectionMatrix(1.0f),
                          camera.kind != ViewKind::Perspective, selected, kSize, kSize,
                          kBackground);
}

int drawnPixels(const RasterFrame& frame) {
    return int(std::count_if(frame.colour.pixels.begin(), frame.colour.pixels.end(),
                             [](const glm::vec4& p) { return p.a == 1.0f; }));
}

TEST(CpuRasterizer, AUnitCubeFaceOnCoversExactlyItsFiftyByFiftyPixels) {
    Scene scene;
    scene.add(NodeKind::Cube, "cube");
    const RasterFrame frame = draw(scene, frontView());
    // x in [-0.5, 0.5]: centres of columns 25 (x = -0.49) to 74 (x = 0.49); 24 is at -0.51.
    EXPECT_EQ(drawnPixels(frame), 50 * 50);
    EXPECT_EQ(frame.colour.at(25, 50).a, 1.0f);
    EXPECT_EQ(frame.colour.at(74, 50).a, 1.0f);
    EXPECT_EQ(frame.colour.at(24, 50), glm::vec4(kBackground, 0.0f));
    EXPECT_EQ(frame.colour.at(50, 75), glm::vec4(kBackground, 0.0f));
    EXPECT_EQ(frame.depth[std::size_t(10 * kSize + 10)], 1.0f);
}

TEST(CpuRasterizer, AFaceTurnedToTheEyeHasFullDiffuseAndHighlight) {
    Scene scene;
    const NodeId cube = scene.add(NodeKind::Cube, "cube");
    Material material;
    material.colour = {0.5f, 0.25f, 0.125f};
    material.ambient = 0.1f;
    material.diffuse = 0.6f;
    material.specular = 0.2f;
    scene.node(cube).material = material;
    const ViewCamera camera = frontView();
    const RasterFrame frame = draw(scene, camera);
    // Orthographic: the eye direction is +z, the face's normal; diffuse 1 and highlight 1.
    const glm::vec3 expected = material.colour * (0.1f + 0.6f) + glm::vec3(0.2f);
    const glm::vec4 centre = frame.colour.at(50, 50);
    EXPECT_NEAR(centre.r, expected.r, 1e-5f);
    EXPECT_NEAR(centre.g, expected.g, 1e-5f);
    EXPECT_NEAR(centre.b, expected.b, 1e-5f);
    // The front face z = 0.5 lies at this window depth.
    const glm::vec4 clip =
        camera.projectionMatrix(1.0f) * camera.viewMatrix() * glm::vec4(0.0f, 0.0f, 0.5f, 1.0f);
    EXPECT_NEAR(frame.depth[std::size_t(50 * kSize + 50)], clip.z / clip.w * 0.5f + 0.5f, 1e-6f);
}

TEST(CpuRasterizer, TheNearerShapeWinsWhicheverIsDrawnFirst) {
    for (const bool nearFirst : {true, false}) {
        Scene scene;
        Transform nearTransform, farTransform;
        nearTransform.translation = {0.3f, 0.0f, 0.5f};
        farTransform.translation = {-0.3f, 0.0f, -0.5f};
        const NodeId first =
            scene.add(NodeKind::Cube, "first", kNoNode, nearFirst ? nearTransform : farTransform);
        const NodeId second =
            scene.add(NodeKind::Cube, "second", kNoNode, nearFirst ? farTransform : nearTransform);
        const NodeId nearCube = nearFirst ? first : second;
        const NodeId farCube = nearFirst ? second : first;
        scene.node(nearCube).material.colour = {1.0f, 0.0f, 0.0f};
        scene.node(farCube).material.colour = {0.0f, 0.0f, 1.0f};
        const RasterFrame frame = draw(scene, frontView());
        // x = 0 lies in both; the near (red) one covers it.
        const glm::vec4 overlap = frame.colour.at(50, 50);
        EXPECT_GT(overlap.r, 0.5f) << "near first: " << nearFirst;
        EXPECT_NEAR(overlap.b, scene.node(nearCube).material.specular, 1e-5f);  // the highlight
        // x = -0.7 only in the far (blue) one.
        EXPECT_GT(frame.colour.at(15, 50).b, 0.5f);
    }
}

TEST(CpuRasterizer, TheSelectedCubeIsOutlinedAlongItsEdgesOnly) {
    Scene scene;
    const NodeId cube = scene.add(NodeKind::Cube, "cube");
    const RasterFrame frame = draw(scene, frontView(), cube);
    const glm::vec4 outline(kSelectionColour, 1.0f);
    // The left edge x = -0.5 falls in column 25 (x from -0.5 to -0.48).
    EXPECT_EQ(frame.colour.at(25, 50), outline);
    EXPECT_EQ(frame.colour.at(50, 25), outline);  // the top edge, row 25
    EXPECT_NE(frame.colour.at(50, 50), outline);  // no diagonal across the face
    EXPECT_NE(frame.colour.at(40, 40), outline);
    // The same scene unselected has no outline colour anywhere.
    const RasterFrame plain = draw(scene, frontView());
    EXPECT_EQ(std::count(plain.colour.pixels.begin(), plain.colour.pixels.end(), outline), 0);
}

TEST(CpuRasterizer, AVolumeNodeIsLeftToTheRayMarcherButItsBoxIsOutlinedWhenSelected) {
    Scene scene;
    const NodeId volume = scene.add(NodeKind::Volume, "volume");
    scene.node(volume).boxExtent = {1.0f, 0.5f, 0.25f};
    EXPECT_EQ(drawnPixels(draw(scene, frontView())), 0);
    const RasterFrame selected = draw(scene, frontView(), volume);
    const glm::vec4 outline(kSelectionColour, 1.0f);
    EXPECT_EQ(selected.colour.at(25, 50), outline);  // x = -0.5
    EXPECT_EQ(selected.colour.at(50, 37), outline);  // y = 0.25: row 37 spans 0.26 to 0.24
    EXPECT_EQ(selected.colour.at(50, 30), glm::vec4(kBackground, 0.0f));  // beyond the box
}

TEST(CpuRasterizer, ACameraInsideASphereSeesItsInsideEverywhere) {
    // Triangles through the near plane are clipped, not dropped, and there is no culling.
    Scene scene;
    Transform big;
    big.scale = glm::vec3(10.0f);  // radius 5 about the origin; the eye is 3.2 from it
    scene.add(NodeKind::Sphere, "sky", kNoNode, big);
    ViewCamera camera = ViewCamera::standard(ViewKind::Perspective);
    const RasterFrame frame = draw(scene, camera);
    EXPECT_EQ(drawnPixels(frame), kSize * kSize);
}

TEST(CpuRasterizer, AShapeHalfBehindTheCameraIsClippedAtTheNearPlane) {
    // A long box from behind the eye to beyond the target: the visible part is drawn.
    Scene scene;
    Transform longBox;
    longBox.scale = {0.2f, 0.2f, 20.0f};
    scene.add(NodeKind::Cube, "beam", kNoNode, longBox);
    ViewCamera camera = ViewCamera::standard(ViewKind::Perspective);
    camera.orbit.azimuthDeg = 0.0f;
    camera.orbit.elevationDeg = 0.0f;
    camera.orbit.target = {0.0f, 0.3f, 0.0f};  // the eye above the beam, looking along it
    const RasterFrame frame = draw(scene, camera);
    EXPECT_GT(drawnPixels(frame), 0);
    EXPECT_LT(drawnPixels(frame), kSize * kSize);
    // Its top face, seen from just above, fills the bottom middle of the picture.
    EXPECT_EQ(frame.colour.at(50, 95).a, 1.0f);
}

}  // namespace
}  // namespace voxscope::core
