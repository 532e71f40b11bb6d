#include "ui/document/volume_layer.h"

#include <algorithm>
#include <utility>

#include "core/cpu/projection_look.h"
#include "ui/transfer/transfer_presets.h"

namespace voxscope::ui {

core::SliceState freshSlices(const core::Volume& volume) {
    // Slicer's layout for a medical volume; a raw volume keeps the scene in the views (the
    // assignment's views of the modelling scene), its voxel planes one click away in each
    // view's selector.
    core::SliceState slices;
    if (volume.patient()) {
        slices.views = {core::SliceViewChoice{core::SliceAxis::Axial, {}},
                        core::SliceViewChoice{core::SliceAxis::Coronal, {}},
                        core::SliceViewChoice{core::SliceAxis::Sagittal, {}}};
    }
    return slices;
}

VolumeLayer freshLayer(core::NodeId node, LoadedVolume data, const core::RenderSettings& liked) {
    VolumeLayer layer;
    layer.node = node;
    layer.source = data.source;
    layer.series = data.series;
    // Its first picture: the automatic function of its histogram (`--tf auto`) rather than the
    // ramp's grey fog; Reset (or the gallery's ramp) gives the ramp.
    layer.transfer = {automaticFunction(*data.volume, &data.histogram), std::nullopt, {}};
    // A box cropped to another volume's corner may hold nothing of this one (it looks like a
    // failed load), and an iso value or a gradient opacity is in the other volume's units.
    const core::RenderSettings defaults;
    layer.settings = liked;
    layer.settings.mode = defaults.mode;
    layer.settings.crop = defaults.crop;
    layer.settings.clip = defaults.clip;
    layer.settings.isoValue = defaults.isoValue;
    layer.settings.gradientOpacity = defaults.gradientOpacity;
    layer.slices = freshSlices(*data.volume);
    layer.data = std::move(data);
    return layer;
}

std::optional<TransferState> transferForModeChange(const VolumeLayer& layer,
                                                   const core::RenderSettings& next) {
    const std::shared_ptr<const core::Volume>& volume = layer.data.volume;
    if (!volume || next.mode == layer.settings.mode) {
        return std::nullopt;
    }
    const TransferState automatic{
        automaticFunction(*volume, &layer.data.histogram), std::nullopt, {}};
    const bool showsGrey =
        layer.transfer.function == core::opaqueGreyRamp() && layer.transfer.peaks.empty();
    if (!showsGrey && layer.transfer != automatic) {
        return std::nullopt;  // the user's own function
    }
    if (!core::isProjection(next.mode)) {
        return showsGrey ? std::optional(automatic) : std::nullopt;
    }
    const std::optional<core::ValueDomain> window =
        core::projectionWindowOf(*volume, next, core::OrbitCamera(), {1, 1});
    if (!window) {
        return std::nullopt;
    }
    return TransferState{core::opaqueGreyRamp(), core::dataRangeOf(*window, volume->units()), {}};
}

const VolumeLayer* VolumeLayers::find(core::NodeId node) const {
    const auto found =
        std::find_if(m_layers.begin(), m_layers.end(),
                     [node](const VolumeLayer& layer) { return layer.node == node; });
    return found == m_layers.end() ? nullptr : &*found;
}

VolumeLayer* VolumeLayers::find(core::NodeId node) {
    return const_cast<VolumeLayer*>(std::as_const(*this).find(node));
}

void VolumeLayers::put(VolumeLayer layer) {
    if (VolumeLayer* existing = find(layer.node)) {
        *existing = std::move(layer);
    } else {
        m_layers.push_back(std::move(layer));
    }
}

}  // namespace voxscope::ui
