// The render settings in a scene file, byte for byte: tests/data/scene-settings holds the
// "settings" blocks of scene files as Voxscope writes them, for the defaults and for every
// setting changed, so that a file saved again with the same settings keeps its bytes.
#include <gtest/gtest.h>

#include <string>

#include "core/io/scene_io.h"
#include "scene_contents.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

// Every setting away from its default, the ones never saved included.
RenderSettings changedSettings() {
    RenderSettings s;
    s.mode = RenderMode::Isosurface;
    s.compositing = Compositing::BackToFront;
    s.shading = false;
    s.phong = {0.3f, 0.65f, 0.45f, 32.0f};
    s.stepVoxels = 0.3f;
    s.gradientStepVoxels = 1.75f;
    s.jitter = true;
    s.jitterFrame = 7;
    s.emptySpaceSkipping = false;
    s.pipeline = Pipeline::Compute;
    s.gradients = Gradients::OnTheFly;
    s.background = {0.1f, 0.2f, 0.3f};
    s.crop = {{0.1f, 0.0f, 0.25f}, {0.9f, 0.5f, 1.0f}};
    s.clip = {true, {0.0f, 1.0f, 0.5f}, -0.125f};
    s.isoValue = -512.5f;
    GradientOpacity::Factors factors;
    for (std::size_t i = 0; i < factors.size(); ++i) {
        factors[i] = float(i) / 255.0f;
    }
    s.gradientOpacity = GradientOpacity(true, 360.0f, factors);
    return s;
}

// The lines of the file from the volume's "settings" key to the brace that closes it.
std::string settingsBlock(const std::string& file) {
    const std::size_t start = file.find("\n    \"settings\": {\n");
    const std::size_t end = file.find("\n    }", start + 1);
    if (start == std::string::npos || end == std::string::npos) {
        ADD_FAILURE() << "no settings block in\n" << file;
        return {};
    }
    const std::size_t lineEnd = file.find('\n', end + 1);
    return file.substr(start + 1, lineEnd - start);
}

std::string fixture(const char* name) {
    return voxscope::test::readFile(
        voxscope::test::fixtureFile(std::string("scene-settings/") + name));
}

TEST(RenderSettingsFile, TheDefaultsAreWrittenByteForByteAsBefore) {
    const std::string expected = fixture("default.txt");
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(settingsBlock(formatScene(test::phantomSceneWith(RenderSettings()))), expected);
}

TEST(RenderSettingsFile, EverySettingChangedIsWrittenByteForByteAsBefore) {
    const std::string expected = fixture("changed.txt");
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(settingsBlock(formatScene(test::phantomSceneWith(changedSettings()))), expected);
}

TEST(RenderSettingsFile, WhatIsSavedReadsBackAndWhatIsNotKeepsItsDefault) {
    const RenderSettings changed = changedSettings();
    RenderSettings expected = changed;
    const RenderSettings defaults;
    expected.jitterFrame = defaults.jitterFrame;
    expected.emptySpaceSkipping = defaults.emptySpaceSkipping;
    expected.pipeline = defaults.pipeline;
    expected.gradients = defaults.gradients;
    const SceneFileContents read =
        parseScene(formatScene(test::phantomSceneWith(changed)), "changed.scene.json");
    EXPECT_EQ(read.volume->settings, expected);
}

}  // namespace
}  // namespace voxscope::core
