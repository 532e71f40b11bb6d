#include "core/io/scene_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/base/input_error.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;

SceneFileContents sampleDocument() {
    SceneFileContents document;
    Scene& scene = document.scene;
    Transform t;
    t.translation = {1.5f, -2.0f, 0.25f};
    t.rotation = glm::normalize(glm::quat(0.9f, 0.1f, 0.3f, -0.2f));
    t.scale = {2.0f, 1.0f, 0.5f};
    const NodeId group = scene.add(NodeKind::Group, "group", kNoNode, t);
    const NodeId cone = scene.add(NodeKind::Cone, "cone \"quoted\"", group);
    scene.node(cone).material.colour = {0.9f, 0.2f, 0.1f};
    scene.node(cone).material.shininess = 64.0f;
    scene.add(NodeKind::Torus, "torus", kNoNode);
    const NodeId volume = scene.add(NodeKind::Volume, "lobster", kNoNode);
    scene.node(volume).boxExtent = {0.93f, 1.0f, 0.24f};
    document.views = {ViewCamera::standard(ViewKind::Perspective),
                      ViewCamera::standard(ViewKind::Top)};
    document.views[0].orbit.azimuthDeg = 12.5f;
    document.views[1].orbit.target = {0.5f, 0.0f, -1.0f};
    VolumeState volumeState;
    volumeState.source = "../shared/data/lobster.raw";
    volumeState.transferFunction.drawLine(10, 0.25f, 90, 0.75f, Channels::all());
    volumeState.settings.mode = RenderMode::AverageIntensityProjection;
    volumeState.settings.stepVoxels = 0.25f;
    volumeState.settings.background = {0.1f, 0.2f, 0.3f};
    volumeState.settings.isoValue = -512.5f;
    document.volume = volumeState;
    return document;
}

SceneFileContents readSceneText(const SceneFileContents& document) {
    return parseScene(formatScene(document), "scene.json");
}

TEST(SceneFile, SaveThenLoadRestoresEveryNodeAndView) {
    voxscope::test::ScratchDir dir;
    const SceneFileContents saved = sampleDocument();
    writeScene(dir.file("scene.json"), saved);
    const SceneFileContents loaded = readScene(dir.file("scene.json"));
    const auto savedOrder = saved.scene.depthFirst(), loadedOrder = loaded.scene.depthFirst();
    ASSERT_EQ(loadedOrder.size(), savedOrder.size());
    for (std::size_t i = 0; i < savedOrder.size(); ++i) {
        const SceneNode& a = saved.scene.node(savedOrder[i]);
        const SceneNode& b = loaded.scene.node(loadedOrder[i]);
        EXPECT_EQ(b.name, a.name);
        EXPECT_EQ(b.kind, a.kind);
        EXPECT_EQ(b.transform, a.transform);
        EXPECT_EQ(b.material, a.material);
        EXPECT_EQ(b.boxExtent, a.boxExtent);
        EXPECT_EQ(b.children.size(), a.children.size());
    }
    ASSERT_EQ(loaded.views.size(), 2u);
    EXPECT_EQ(loaded.views[0].kind, ViewKind::Perspective);
    EXPECT_EQ(loaded.views[0].orbit.azimuthDeg, 12.5f);
    EXPECT_EQ(loaded.views[1].kind, ViewKind::Top);
    EXPECT_EQ(loaded.views[1].orbit.target, glm::vec3(0.5f, 0.0f, -1.0f));
    ASSERT_TRUE(loaded.volume);
    EXPECT_EQ(loaded.volume->source, saved.volume->source);
    EXPECT_TRUE(loaded.volume->transferFunction == saved.volume->transferFunction);  // bit-exact
    EXPECT_EQ(loaded.volume->settings.mode, RenderMode::AverageIntensityProjection);
    EXPECT_EQ(loaded.volume->settings.stepVoxels, 0.25f);
    EXPECT_EQ(loaded.volume->settings.background, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(loaded.volume->settings.shading, saved.volume->settings.shading);
    EXPECT_EQ(loaded.volume->settings.isoValue, -512.5f);
    EXPECT_TRUE(loaded.volume->settings == saved.volume->settings);
}

TEST(SceneFile, ATransferRangeComesBackWithItsFunction) {
    SceneFileContents saved = sampleDocument();
    EXPECT_FALSE(readSceneText(saved).volume->transferRange);  // none set: none read
    saved.volume->transferRange = DataRange{-1000.0, 3000.0};
    const std::string text = formatScene(saved);
    EXPECT_THAT(text, HasSubstr("\"transfer_range\": [\n      -1000.0,\n      3000.0\n    ]"));
    const SceneFileContents loaded = parseScene(text, "ranged.scene.json");
    EXPECT_EQ(loaded.volume->transferRange, saved.volume->transferRange);
    EXPECT_TRUE(loaded.volume->transferFunction == saved.volume->transferFunction);
}

std::string refusal(std::string_view json) {
    try {
        parseScene(json, "bad.scene.json");
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("bad.scene.json"));
        return e.what();
    }
    ADD_FAILURE() << "accepted " << json;
    return {};
}

TEST(SceneFile, RefusesWhatIsNotAScene) {
    EXPECT_THAT(refusal("{"), HasSubstr("not JSON"));
    EXPECT_THAT(refusal("663e0663e0"), HasSubstr("not valid JSON"));  // found by the fuzzer
    // Also found by the fuzzer (tests/data/fuzz-regressions): a version that is an array.
    EXPECT_THAT(refusal(voxscope::test::readFile(
                    voxscope::test::fixtureFile("fuzz-regressions/scene-version-array.json"))),
                HasSubstr("version"));
    EXPECT_THAT(refusal(R"({"format": 5, "version": 1, "nodes": []})"),
                HasSubstr("voxscope-scene"));
    EXPECT_THAT(refusal("[]"), HasSubstr("voxscope-scene"));
    EXPECT_THAT(refusal(R"({"format": "voxscope-scene", "version": 9, "nodes": []})"),
                HasSubstr("version"));
    EXPECT_THAT(refusal(R"({"format": "voxscope-scene", "version": 1})"), HasSubstr("nodes"));
    EXPECT_THAT(refusal(R"({"format": "voxscope-scene", "version": 1, "nodes": [
        {"name": "x", "kind": "teapot", "transform": {}}]})"),
                HasSubstr("teapot"));
    EXPECT_THAT(refusal(R"({"format": "voxscope-scene", "version": 1, "nodes": [
        {"name": "x", "kind": "cube", "transform": {"translation": [1, 2],
         "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}}]})"),
                HasSubstr("3 numbers"));
    EXPECT_THAT(refusal(R"({"format": "voxscope-scene", "version": 1, "nodes": [
        {"name": 5, "kind": "cube", "transform": {"translation": [1, 2, 3],
         "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}}]})"),
                HasSubstr("string"));
}

TEST(SceneFile, RefusesAnUnknownRenderMode) {
    voxscope::test::ScratchDir dir;
    writeScene(dir.file("scene.json"), sampleDocument());
    std::string json = voxscope::test::readFile(dir.file("scene.json"));
    const std::size_t at = json.find("\"average\"");
    ASSERT_NE(at, std::string::npos);
    json.replace(at, 9, "\"teapot\"");
    EXPECT_THAT(refusal(json), HasSubstr("mode: expected dvr, mip, minip, average or iso, found"));
}

TEST(SceneFile, TheSliceViewsStateRoundTrips) {
    voxscope::test::ScratchDir dir;
    SceneFileContents saved = sampleDocument();
    SliceState& slices = saved.volume->slices;
    slices.display = {WindowLevel{80.0, 40.0}, true};
    slices.crosshair = glm::dvec3(-12.5, 30.25, 101.0);
    slices.views[0] = {SliceAxis::Axial, 101.0};
    slices.views[1] = {SliceAxis::Coronal, std::nullopt};  // the middle slice
    slices.views[2] = {std::nullopt, std::nullopt};        // the scene
    writeScene(dir.file("scene.json"), saved);
    const SceneFileContents loaded = readScene(dir.file("scene.json"));
    ASSERT_TRUE(loaded.volume);
    EXPECT_TRUE(loaded.volume->slices == slices);
    EXPECT_EQ(loaded.volume->slices.views[0].positionMm, 101.0);
    EXPECT_EQ(loaded.volume->slices.display.window, (WindowLevel{80.0, 40.0}));
}

TEST(SceneFile, AVolumeWithoutSliceStateShowsTheSceneInEveryView) {
    voxscope::test::ScratchDir dir;
    writeScene(dir.file("scene.json"), sampleDocument());
    nlohmann::json json = nlohmann::json::parse(voxscope::test::readFile(dir.file("scene.json")));
    ASSERT_EQ(json["volume"].erase("slices"), 1u);  // as written before the slice views
    const SceneFileContents loaded = parseScene(json.dump(), "older.scene.json");
    ASSERT_TRUE(loaded.volume);
    EXPECT_TRUE(loaded.volume->slices == SliceState());
}

TEST(SceneFile, RefusesAnUnknownSliceAxis) {
    voxscope::test::ScratchDir dir;
    SceneFileContents document = sampleDocument();
    document.volume->slices.views[0].axis = SliceAxis::Sagittal;
    writeScene(dir.file("scene.json"), document);
    std::string json = voxscope::test::readFile(dir.file("scene.json"));
    const std::size_t at = json.find("\"sagittal\"");
    ASSERT_NE(at, std::string::npos);
    json.replace(at, 10, "\"oblique\"");
    EXPECT_THAT(refusal(json), HasSubstr("axial, coronal, sagittal, i, j or k"));
}

TEST(SceneFile, PeaksComeBackAsObjectsOverTheirBase) {
    SceneFileContents saved = sampleDocument();
    saved.volume->transferRange = DataRange{-1000.0, 3000.0};
    // Values that need every digit: a centre of 1/3 HU, a width of 0.1, colours as floats.
    saved.volume->transferPeaks = {{1.0 / 3.0, 0.1, glm::vec4(0.35f, 0.8f, 1.0f, 0.6f)},
                                   {-420.0, 80.0, glm::vec4(1.0f, 0.0f, 0.0f, 0.25f)}};
    const SceneFileContents loaded = readSceneText(saved);
    ASSERT_TRUE(loaded.volume);
    EXPECT_EQ(loaded.volume->transferPeaks, saved.volume->transferPeaks);            // bit-exact
    EXPECT_TRUE(loaded.volume->transferFunction == saved.volume->transferFunction);  // the base
    EXPECT_TRUE(readSceneText(sampleDocument()).volume->transferPeaks.empty());      // none: none
}

TEST(SceneFile, RefusesAPeakWithoutAPositiveWidthOrWithAColourOutOfRange) {
    SceneFileContents document = sampleDocument();
    document.volume->transferPeaks = {{10.0, 5.0, glm::vec4(0.5f)}};
    nlohmann::json json = nlohmann::json::parse(formatScene(document));
    json["volume"]["transfer_peaks"][0]["width"] = 0.0;
    EXPECT_THAT(refusal(json.dump()), HasSubstr("positive width"));
    json["volume"]["transfer_peaks"][0]["width"] = 5.0;
    json["volume"]["transfer_peaks"][0]["colour"][3] = 1.5;
    EXPECT_THAT(refusal(json.dump()), HasSubstr("components in [0, 1]"));
}

TEST(SceneFile, GradientOpacityRoundTripsExactly) {
    voxscope::test::ScratchDir dir;
    SceneFileContents saved = sampleDocument();
    EXPECT_EQ(readSceneText(saved).volume->settings.gradientOpacity, GradientOpacity());
    GradientOpacity function = GradientOpacity::fromPoints({{0.0, 0.0}, {90.0, 1.0}, {360.0, 1.0}});
    function.drawLine(200, 0.3f, 230, 0.1f);  // factors that are not on the points' lines
    saved.volume->settings.gradientOpacity = function;
    writeScene(dir.file("scene.json"), saved);
    const SceneFileContents loaded = readScene(dir.file("scene.json"));
    ASSERT_TRUE(loaded.volume);
    EXPECT_EQ(loaded.volume->settings.gradientOpacity, function);
    EXPECT_EQ(loaded.volume->settings.gradientOpacity.maxMagnitude(), 360.0f);
    // Switched off, the table stays with the scene for the next time it is switched on.
    saved.volume->settings.gradientOpacity.setEnabled(false);
    EXPECT_EQ(readSceneText(saved).volume->settings.gradientOpacity,
              saved.volume->settings.gradientOpacity);
}

TEST(SceneFile, RefusesAGradientOpacityOfTheWrongShape) {
    SceneFileContents document = sampleDocument();
    document.volume->settings.gradientOpacity =
        GradientOpacity::fromPoints({{0.0, 0.0}, {50.0, 1.0}});
    nlohmann::json json = nlohmann::json::parse(formatScene(document));
    nlohmann::json& gradient = json["volume"]["settings"]["gradient_opacity"];
    ASSERT_TRUE(gradient.is_object());
    nlohmann::json shortList = json;
    shortList["volume"]["settings"]["gradient_opacity"]["factors"].erase(0);
    EXPECT_THAT(refusal(shortList.dump()), HasSubstr("256 factors, found 255 values"));
    nlohmann::json outside = json;
    outside["volume"]["settings"]["gradient_opacity"]["factors"][7] = 1.5;
    EXPECT_THAT(refusal(outside.dump()), HasSubstr("factors in [0, 1], found 1.5 at entry 7"));
    nlohmann::json zeroSpan = json;
    zeroSpan["volume"]["settings"]["gradient_opacity"]["max_magnitude"] = 0.0;
    EXPECT_THAT(refusal(zeroSpan.dump()), HasSubstr("max_magnitude"));
}

}  // namespace
}  // namespace voxscope::core
