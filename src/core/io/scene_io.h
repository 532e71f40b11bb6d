#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene/render_settings.h"
#include "core/scene/scene.h"
#include "core/scene/view_camera.h"
#include "core/transfer/transfer_function.h"
#include "core/transfer/transfer_peaks.h"
#include "core/volume/slice_state.h"

namespace voxscope::core {

/// The volume node's data: where it came from and how it is drawn.
struct VolumeState {
    std::string source;  // a raw file's path or phantom:NAME[:N] (volume_source.h)
    TransferFunction transferFunction;
    RenderSettings settings;
    std::string series;  // a DICOM folder's series UID; empty: the one with the most images
    /// The data-unit range the transfer function covers; none: the volume's default.
    std::optional<DataRange> transferRange;
    SliceState slices;  // what the slice views show
    /// The peaks laid over transferFunction, stored apart so that they can still be
    /// dragged after reopening; transferFunction is the base under them.
    TransferPeaks transferPeaks;
};

/// What a scene file holds: the node tree, the viewports' cameras and the volume's state.
struct SceneFileContents {
    Scene scene;
    std::vector<ViewCamera> views;
    std::optional<VolumeState> volume;
};

/// The scene as JSON: {"format": "voxscope-scene", "version": 1, "nodes": [...], "views": [...]},
/// nodes nested as in the tree (ids are not stored; loading makes new ones).
std::string formatScene(const SceneFileContents& contents);
/// Throws InputError naming the source and what is wrong; nothing is half-loaded.
SceneFileContents parseScene(std::string_view json, std::string_view sourceName);

SceneFileContents readScene(const std::filesystem::path& path);
/// Atomic (writeFileAtomically): a failed save keeps the old file.
void writeScene(const std::filesystem::path& path, const SceneFileContents& contents);

}  // namespace voxscope::core
