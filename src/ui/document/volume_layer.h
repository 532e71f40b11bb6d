#pragma once

#include <QString>
#include <QStringList>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "core/scene/render_settings.h"
#include "core/scene/scene.h"
#include "core/transfer/transfer_function.h"
#include "core/transfer/transfer_peaks.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/histogram.h"
#include "core/volume/slice_state.h"
#include "core/volume/volume.h"

namespace voxscope::ui {

/// A volume as loaded, with what was computed from it once.
struct LoadedVolume {
    std::shared_ptr<const core::Volume> volume;
    core::Histogram histogram;
    /// Made on the loader's thread so that the first shaded frame does not stall the window
    /// (a few hundred ms for 256^3); null for volumes too large for them, or not made.
    std::shared_ptr<const core::GradientVolume> gradients;
    /// For empty-space skipping on the CPU, made on the loader's thread too; null: no leaps.
    std::shared_ptr<const core::BrickGrid> bricks;
    QString source;  // the file's path, or phantom:NAME[:N]
    QString series;  // the DICOM series read from a folder of several; empty: the largest
    /// What the file holds beyond the volume shown ("4D file: the first of its 2 volumes is
    /// shown"), in the reader's words.
    QStringList notes;
    /// A copy the GPU can hold (ui/loading/volume_fit.h) has the box-filter factors it was made
    /// with and the source's dims; a volume as loaded has factors (1, 1, 1).
    glm::ivec3 factors{1};
    glm::ivec3 sourceDims{0};
    bool isDownsampled() const { return factors != glm::ivec3(1); }
};

/// The transfer function with the data-unit range its 256 entries cover (contracts section 5);
/// no range: the volume's default ([min, max], or [0, 255] for 8-bit raw files). `function` is
/// the base that freehand strokes, Smooth and presets edit; the peaks lie over it as objects
/// that can be dragged, and the views get the two flattened (core::applyPeaks).
struct TransferState {
    core::TransferFunction function;
    std::optional<core::DataRange> range;
    core::TransferPeaks peaks;
    bool operator==(const TransferState&) const = default;
};

/// Everything one volume node shows and a scene file keeps of it: where its data comes from,
/// the data, how it is classified and drawn, and what the slice views show of it. The data is
/// shared, never copied, so an undo step can hold a layer whole for little memory.
struct VolumeLayer {
    core::NodeId node = core::kNoNode;
    /// The volume the scene names, as a raw file's absolute path or phantom:NAME[:N], with the
    /// DICOM series chosen; kept while `data` has not loaded (failed, declined or still
    /// loading), so that a re-save does not drop it. Empty for none.
    QString source;
    QString series;
    LoadedVolume data;  // null volume: not loaded (yet)
    TransferState transfer;
    core::RenderSettings settings;
    core::SliceState slices;
};

/// A layer for a volume opened on its own, with nothing of the layer it replaces but the
/// settings that describe how the user likes pictures drawn (step, lighting, background,
/// pipeline): the cut (crop box, clip plane), the mode, the iso value and the gradient opacity
/// belong to a volume's values and start at their defaults; the transfer function is the
/// automatic one of the volume's histogram and the slice views start as freshSlices says.
VolumeLayer freshLayer(core::NodeId node, LoadedVolume data, const core::RenderSettings& liked);

/// The transfer state a change of the layer's render settings to `next` brings with it, so that
/// a projection reads like a radiograph until the user picks a function (contracts section 6,
/// "Projections' default look"): into a projection mode, or from one projection to another,
/// while the layer shows its automatic function or the radiograph's grey, that grey over the
/// window of what the projection shows (core/cpu/projection_look.h, seen from the 3D view's
/// first camera: orbiting does not re-window); out of the projections while it shows the grey,
/// the automatic function again. None where the mode keeps its kind, the user's function is
/// shown, or the projection shows one value everywhere (a MinIP that meets air all round).
std::optional<TransferState> transferForModeChange(const VolumeLayer& layer,
                                                   const core::RenderSettings& next);

/// What the slice views of a freshly opened volume show: axial, coronal and sagittal for a
/// volume with patient orientation, the scene in every view for a raw one.
core::SliceState freshSlices(const core::Volume& volume);

/// The document's layers, one per volume node, keyed by the node's id. A layer outlives its
/// node's removal from the scene, so that undoing the removal finds it again.
class VolumeLayers {
public:
    const VolumeLayer* find(core::NodeId node) const;
    VolumeLayer* find(core::NodeId node);
    /// Adds the layer, or replaces the one of its node.
    void put(VolumeLayer layer);
    bool empty() const { return m_layers.empty(); }
    auto begin() const { return m_layers.begin(); }
    auto end() const { return m_layers.end(); }

private:
    std::vector<VolumeLayer> m_layers;
};

}  // namespace voxscope::ui
