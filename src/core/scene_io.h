#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene.h"
#include "core/view_camera.h"

namespace voxscope::core {

/// What a scene file holds: the node tree and the viewports' cameras.
struct SceneDocument {
    Scene scene;
    std::vector<ViewCamera> views;
};

/// The scene as JSON: {"format": "voxscope-scene", "version": 1, "nodes": [...], "views": [...]},
/// nodes nested as in the tree (ids are not stored; loading makes new ones).
std::string formatScene(const SceneDocument& document);
/// Throws InputError naming the source and what is wrong; nothing is half-loaded.
SceneDocument parseScene(std::string_view json, std::string_view sourceName);

SceneDocument readScene(const std::filesystem::path& path);
/// Atomic (writeFileAtomically): a failed save keeps the old file.
void writeScene(const std::filesystem::path& path, const SceneDocument& document);

}  // namespace voxscope::core
