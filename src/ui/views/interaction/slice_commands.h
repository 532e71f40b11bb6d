#pragma once

#include <QPointF>
#include <cstddef>
#include <vector>

#include "core/volume/volume_slice.h"
#include "ui/document/merge_key.h"

class QMenu;

namespace voxscope::ui {

class SceneDocument;
class SliceCanvas;

/// What the slice tools and the slice menu do to the document's slice state: a 2D view's
/// slice (`view`: 0 top, 1 front, 2 side), the window the slice views share, the crosshair.
namespace slice_commands {

/// CT windows in Hounsfield units.
struct Preset {
    const char* name;
    core::WindowLevel window;
};
const std::vector<Preset>& ctPresets();

/// Moves the view's slice by `slices` from the one `canvas` shows (clamped to the volume).
void step(SceneDocument& document, std::size_t view, const SliceCanvas& canvas, int slices);
/// The slice views' window (at least a millionth wide); edits with equal keys are one step.
void setWindowLevel(SceneDocument& document, core::WindowLevel window, MergeKey mergeKey = {});
void applyPreset(SceneDocument& document, std::size_t index);
/// The volume's [min, max].
void applyFullRange(SceneDocument& document);
/// Back to the window of the volume's histogram (SceneDocument::sliceWindow).
void applyAutomatic(SceneDocument& document);
void setThroughTransferFunction(SceneDocument& document, bool through);
/// The crosshair to the patient point under a point of the canvas, where it shows the slice.
void moveCrosshairTo(SceneDocument& document, const SliceCanvas& canvas, QPointF point);
/// The right-click menu's entries: the presets (with their keys), the full range, the
/// automatic window and the transfer function's colours.
void addMenuEntries(QMenu& menu, SceneDocument& document);

}  // namespace slice_commands
}  // namespace voxscope::ui
