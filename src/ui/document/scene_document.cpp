#include "ui/document/scene_document.h"

#include <algorithm>
#include <type_traits>

#include <glm/common.hpp>

#include "core/base/check.h"
#include "ui/document/snapshot_command.h"

namespace voxscope::ui {

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {}

void SceneDocument::select(core::NodeId id) {
    const core::NodeId valid = (id != core::kNoNode && m_scene.contains(id)) ? id : core::kNoNode;
    if (valid != m_selected) {
        m_selected = valid;
        emit selectionChanged(m_selected);
    }
}

QString SceneDocument::nameOf(core::NodeId id) const {
    return QString::fromStdString(m_scene.node(id).name);
}

const VolumeLayer& SceneDocument::layer() const {
    const VolumeLayer* active = m_layers.find(m_active);
    return active ? *active : m_standing;
}

VolumeLayer& SceneDocument::layerAt(core::NodeId node) {
    if (node == core::kNoNode) {
        return m_standing;
    }
    VolumeLayer* found = m_layers.find(node);
    VOXSCOPE_CHECK(found);  // a step names only a layer that the steps before it made
    return *found;
}

void SceneDocument::settle(const VolumeLayer& before) {
    // A removed volume node's layer stays active, as the data stayed loaded before there were
    // layers: the panels keep its function and settings, and undoing the removal shows it as
    // it was; a scene without a volume node whose layer is gone shows the standing layer.
    const core::NodeId node = volumeNode();
    if (m_layers.find(node)) {
        m_active = node;
    } else if (node != core::kNoNode || !m_layers.find(m_active)) {
        m_active = core::kNoNode;
    }
    const VolumeLayer& now = layer();
    const bool dataChanged = now.data.volume != before.data.volume ||
                             now.data.gradients != before.data.gradients ||
                             now.data.bricks != before.data.bricks;
    if (dataChanged) {
        ++m_volumeVersion;
    }
    // A range, or another volume, changes what the entries mean even where the flattened
    // function stays the same: the views hear of it either way. With a range set too: the
    // stored values it maps to are the new volume's (a scene's volume arriving under its
    // saved range had its views, histogram and axis left on the previous domain).
    const bool shownChanged = updateShownFunction();
    const bool transferChanged = shownChanged || now.transfer != before.transfer || dataChanged;
    if (dataChanged || now.source != before.source || now.series != before.series) {
        emit volumeChanged();
    }
    if (transferChanged) {
        emit transferFunctionChanged();  // after the volume: listeners see the new data
    }
    if (now.settings != before.settings) {
        emit renderSettingsChanged();
    }
    if (now.slices.display != before.slices.display) {
        emit sliceDisplayChanged();
    }
    if (now.slices.views != before.slices.views) {
        emit sliceViewsChanged();
    }
    if (now.slices.crosshair != before.slices.crosshair) {
        emit crosshairChanged();
    }
}

bool SceneDocument::updateShownFunction() {
    const TransferState& transfer = layer().transfer;
    core::TransferFunction shown =
        core::applyPeaks(transfer.function, transfer.peaks, transferRange());
    if (shown == m_shownFunction) {
        return false;
    }
    m_shownFunction = std::move(shown);
    ++m_transferVersion;
    return true;
}

template <class Part>
void SceneDocument::pushEdit(const QString& text, Part before, Part after, MergeKey mergeKey) {
    // One merge id per kind of part; an opening never merges.
    constexpr int kind = std::is_same_v<Part, core::Scene>                       ? 1
                         : std::is_same_v<Part, LayerPart<TransferState>>        ? 2
                         : std::is_same_v<Part, LayerPart<core::RenderSettings>> ? 3
                         : std::is_same_v<Part, LayerPart<core::SliceDisplay>>   ? 4
                                                                                 : -1;
    m_undoStack.push(new SnapshotCommand<SceneDocument, Part>(*this, text, std::move(before),
                                                              std::move(after), mergeKey, kind));
}

void SceneDocument::editScene(const QString& text, core::Scene after, MergeKey mergeKey) {
    pushEdit(text, m_scene, std::move(after), mergeKey);
}

void SceneDocument::editLayers(const QString& text, LayeredScene after) {
    pushEdit(text, LayeredScene{m_scene, m_layers, m_active}, std::move(after));
}

namespace {

// Which member of a layer a part of it is.
TransferState& partOf(VolumeLayer& layer, const TransferState*) { return layer.transfer; }
core::RenderSettings& partOf(VolumeLayer& layer, const core::RenderSettings*) {
    return layer.settings;
}
core::SliceDisplay& partOf(VolumeLayer& layer, const core::SliceDisplay*) {
    return layer.slices.display;
}

}  // namespace

template <class Value>
void SceneDocument::editLayer(const QString& text, Value after, MergeKey mergeKey) {
    const Value& now = partOf(layerAt(m_active), static_cast<const Value*>(nullptr));
    if (after == now) {
        return;
    }
    pushEdit(text, LayerPart<Value>{m_active, now}, LayerPart<Value>{m_active, std::move(after)},
             mergeKey);
}

void SceneDocument::restorePart(const core::Scene& scene) {
    replaceState(scene, m_layers, m_standing, m_active);
}

void SceneDocument::restorePart(const LayeredScene& state) {
    replaceState(state.scene, state.layers, m_standing, state.active);
}

void SceneDocument::replaceState(core::Scene scene, VolumeLayers layers, VolumeLayer standing,
                                 core::NodeId active) {
    const VolumeLayer before = layer();
    m_scene = std::move(scene);
    m_layers = std::move(layers);
    m_standing = std::move(standing);
    m_active = active;
    // Drop a selection whose node is gone before anyone hears of the new scene, so that no
    // listener looks up a node that no longer exists.
    const bool selectionLost = m_selected != core::kNoNode && !m_scene.contains(m_selected);
    if (selectionLost) {
        m_selected = core::kNoNode;
    }
    settle(before);  // the volume node may have come or gone, and with it the active layer
    emit sceneChanged();
    if (selectionLost) {
        emit selectionChanged(m_selected);
    }
}

core::NodeId SceneDocument::addNode(core::NodeKind kind, const QString& name,
                                    const core::Transform& transform) {
    core::Scene after = m_scene;
    const core::NodeId id = after.add(kind, name.toStdString(), core::kNoNode, transform);
    editScene(tr("Add %1").arg(name), std::move(after));
    select(id);
    return id;
}

void SceneDocument::removeNode(core::NodeId id) {
    if (!m_scene.contains(id)) {
        return;
    }
    core::Scene after = m_scene;
    after.remove(id);
    editScene(tr("Delete %1").arg(nameOf(id)), std::move(after));
}

core::NodeId SceneDocument::duplicateNode(core::NodeId id) {
    if (!m_scene.contains(id)) {
        return core::kNoNode;
    }
    core::Scene after = m_scene;
    const core::SceneNode original = after.node(id);  // a copy: add() may move the nodes
    const core::NodeId copy =
        after.add(original.kind, original.name + " copy", original.parent, original.transform);
    after.node(copy).material = original.material;
    after.node(copy).boxExtent = original.boxExtent;
    editScene(tr("Duplicate %1").arg(QString::fromStdString(original.name)), std::move(after));
    select(copy);
    return copy;
}

void SceneDocument::setTransform(core::NodeId id, const core::Transform& transform,
                                 MergeKey mergeKey) {
    if (!m_scene.contains(id) || m_scene.node(id).transform == transform) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).transform = transform;
    editScene(tr("Move %1").arg(nameOf(id)), std::move(after), mergeKey);
}

void SceneDocument::setMaterial(core::NodeId id, const core::Material& material,
                                MergeKey mergeKey) {
    if (!m_scene.contains(id) || m_scene.node(id).material == material) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).material = material;
    editScene(tr("Change material of %1").arg(nameOf(id)), std::move(after), mergeKey);
}

void SceneDocument::rename(core::NodeId id, const QString& name) {
    if (!m_scene.contains(id) || name.isEmpty() || m_scene.node(id).name == name.toStdString()) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).name = name.toStdString();
    editScene(tr("Rename to %1").arg(name), std::move(after));
}

bool SceneDocument::reparent(core::NodeId id, core::NodeId newParent, int index) {
    core::Scene after = m_scene;
    if (!m_scene.contains(id) || !after.reparent(id, newParent, index)) {
        return false;
    }
    editScene(tr("Move %1 in the tree").arg(nameOf(id)), std::move(after));
    return true;
}

void SceneDocument::setTransferFunction(const core::TransferFunction& function, const QString& text,
                                        MergeKey mergeKey) {
    TransferState after = layer().transfer;
    after.function = function;
    editLayer(text, std::move(after), mergeKey);
}

void SceneDocument::setTransferState(const TransferState& state, const QString& text) {
    editLayer(text, state);
}

void SceneDocument::addTransferPeak(double dataValue, const glm::vec4& colour, double width) {
    const core::DataRange range = transferRange();
    TransferState after = layer().transfer;
    after.peaks.push_back({dataValue,
                           std::max(width, core::kMinPeakWidthFraction * (range.high - range.low)),
                           glm::clamp(colour, 0.0f, 1.0f)});
    editLayer(tr("Add a peak at %1").arg(dataValue, 0, 'g', 5), std::move(after));
}

void SceneDocument::setTransferPeak(std::size_t index, core::TransferPeak peak, MergeKey mergeKey) {
    const core::TransferPeaks& peaks = layer().transfer.peaks;
    if (index >= peaks.size()) {
        return;
    }
    const core::DataRange range = transferRange();
    peak.width = std::max(peak.width, core::kMinPeakWidthFraction * (range.high - range.low));
    peak.colour = glm::clamp(peak.colour, 0.0f, 1.0f);
    const QString text = tr("Change the peak at %1").arg(peaks[index].centre, 0, 'g', 5);
    TransferState after = layer().transfer;
    after.peaks[index] = peak;
    editLayer(text, std::move(after), mergeKey);
}

void SceneDocument::removeTransferPeak(std::size_t index) {
    const core::TransferPeaks& peaks = layer().transfer.peaks;
    if (index >= peaks.size()) {
        return;
    }
    const QString text = tr("Remove the peak at %1").arg(peaks[index].centre, 0, 'g', 5);
    TransferState after = layer().transfer;
    after.peaks.erase(after.peaks.begin() + std::ptrdiff_t(index));
    editLayer(text, std::move(after));
}

void SceneDocument::restorePart(const LayerPart<TransferState>& part) {
    const VolumeLayer before = layer();
    layerAt(part.node).transfer = part.value;
    settle(before);
}

void SceneDocument::setRenderSettings(const core::RenderSettings& settings, MergeKey mergeKey) {
    const std::optional<TransferState> transfer =
        m_layers.find(m_active) ? transferForModeChange(layer(), settings) : std::nullopt;
    if (!transfer) {
        editLayer(tr("Change the render settings"), settings, mergeKey);
        return;
    }
    // The mode and the function it brings are one step: undo gives back both.
    LayeredScene after{m_scene, m_layers, m_active};
    VolumeLayer changed = *after.layers.find(m_active);
    changed.settings = settings;
    changed.transfer = *transfer;
    after.layers.put(std::move(changed));
    editLayers(tr("Change the render settings"), std::move(after));
}

void SceneDocument::setGradientOpacity(const core::GradientOpacity& function, const QString& text,
                                       MergeKey mergeKey) {
    core::RenderSettings settings = layer().settings;
    settings.gradientOpacity = function;
    editLayer(text, std::move(settings), mergeKey);
}

void SceneDocument::restorePart(const LayerPart<core::RenderSettings>& part) {
    const VolumeLayer before = layer();
    layerAt(part.node).settings = part.value;
    settle(before);
}

void SceneDocument::setSliceDisplay(const core::SliceDisplay& display, MergeKey mergeKey) {
    const core::SliceDisplay& now = layer().slices.display;
    const QString text = display.window == now.window
                             ? tr("Show the slices through the transfer function")
                             : tr("Change the slice window");
    editLayer(text, display, mergeKey);
}

void SceneDocument::restorePart(const LayerPart<core::SliceDisplay>& part) {
    const VolumeLayer before = layer();
    layerAt(part.node).slices.display = part.value;
    settle(before);
}

void SceneDocument::setSliceView(std::size_t view, const core::SliceViewChoice& choice) {
    core::SliceState& slices = layerAt(m_active).slices;
    if (view >= slices.views.size() || slices.views[view] == choice) {
        return;
    }
    slices.views[view] = choice;
    emit sliceViewsChanged();
}

void SceneDocument::setCrosshair(glm::dvec3 patient) {
    layerAt(m_active).slices.crosshair = patient;
    emit crosshairChanged();
}

}  // namespace voxscope::ui
