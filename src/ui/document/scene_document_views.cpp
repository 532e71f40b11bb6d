// What the views ask of the document: what a click meets, the frame to draw, and the ranges
// and windows the active volume is shown through.
#include <algorithm>

#include "core/cpu/ray_queries.h"
#include "core/volume/value_domain.h"
#include "ui/document/scene_document.h"

namespace voxscope::ui {

std::optional<core::PickHit> SceneDocument::pick(const core::Ray& worldRay) const {
    const core::NodeId node = volumeNode();
    const VolumeLayer& volume = layer();
    if (!volume.data.volume || node == core::kNoNode) {
        return core::pick(m_scene, worldRay);  // a volume node without data: its box
    }
    const core::VolumeScene volumeScene{*volume.data.volume, m_shownFunction, valueDomain(),
                                        m_scene.worldMatrix(node)};
    const core::VisibleVolume visible{node, [&](const core::Ray& ray) {
                                          return core::visibleDistance(volumeScene, volume.settings,
                                                                       ray, kPickOpacity);
                                      }};
    return core::pick(m_scene, worldRay, &visible);
}

std::optional<double> SceneDocument::valueShownAlong(const core::Ray& worldRay) const {
    const core::NodeId node = volumeNode();
    const VolumeLayer& volume = layer();
    if (!volume.data.volume || node == core::kNoNode) {
        return std::nullopt;
    }
    const core::VolumeScene volumeScene{*volume.data.volume, m_shownFunction, valueDomain(),
                                        m_scene.worldMatrix(node)};
    const std::optional<float> stored =
        core::halfOpacityValue(volumeScene, volume.settings, worldRay);
    return stored ? std::optional<double>(volume.data.volume->units().value(*stored))
                  : std::nullopt;
}

core::ViewFrame SceneDocument::viewFrame() const {
    const VolumeLayer& volume = layer();
    core::ViewFrame frame;
    frame.scene = m_scene;
    frame.selected = m_selected;
    frame.volumeNode = volumeNode();
    frame.volume = {volume.data.volume, volume.data.gradients, volume.data.bricks, m_volumeVersion};
    frame.transferFunction = m_shownFunction;
    frame.transferVersion = m_transferVersion;
    frame.valueDomain = valueDomain();
    frame.settings = volume.settings;
    return frame;
}

core::ValueDomain SceneDocument::valueDomain() const {
    const VolumeLayer& volume = layer();
    if (!volume.data.volume) {
        return {};
    }
    const core::Volume& data = *volume.data.volume;
    return volume.transfer.range ? core::domainForDataRange(*volume.transfer.range, data.units())
                                 : core::defaultValueDomain(data);
}

core::DataRange SceneDocument::transferRange() const {
    const VolumeLayer& volume = layer();
    if (volume.transfer.range) {
        return *volume.transfer.range;
    }
    const core::DataUnits units =
        volume.data.volume ? volume.data.volume->units() : core::DataUnits{};
    return core::dataRangeOf(valueDomain(), units);
}

core::WindowLevel SceneDocument::sliceWindow() const {
    const VolumeLayer& volume = layer();
    if (volume.slices.display.window) {
        return *volume.slices.display.window;
    }
    return volume.data.volume ? core::robustWindowLevel(*volume.data.volume, volume.data.histogram)
                              : core::WindowLevel{};
}

bool SceneDocument::showsSlices() const {
    const VolumeLayer& volume = layer();
    return volume.data.volume &&
           std::any_of(volume.slices.views.begin(), volume.slices.views.end(),
                       [](const auto& view) { return view.axis.has_value(); });
}

}  // namespace voxscope::ui
