#pragma once

// Scene files' contents for the tests of what a scene file keeps.
#include "core/io/scene_io.h"

namespace voxscope::test {

/// A scene of one small phantom volume drawn with these settings.
inline core::SceneFileContents phantomSceneWith(const core::RenderSettings& settings) {
    core::SceneFileContents document;
    core::VolumeState volume;
    volume.source = "phantom:shepp-logan:16";
    volume.settings = settings;
    document.volume = volume;
    return document;
}

}  // namespace voxscope::test
