#include "ui/document/scene_document.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <QDir>
#include <QFileInfo>
#include <QUndoCommand>
#include <glm/common.hpp>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/ray_queries.h"
#include "core/scene/patient_placement.h"
#include "ui/transfer/transfer_presets.h"

namespace voxscope::ui {

namespace {

// QUndoStack asks two commands to merge only where their ids are equal and not -1: one id per
// kind of state (one not listed never merges), and mergeWith then compares the keys whole.
template <class State>
constexpr int kCommandId = -1;
template <>
constexpr int kCommandId<core::Scene> = 1;
template <>
constexpr int kCommandId<TransferState> = 2;
template <>
constexpr int kCommandId<core::RenderSettings> = 3;
template <>
constexpr int kCommandId<core::SliceDisplay> = 4;

// A freshly opened medical volume (it has patient orientation) shows axial, coronal and
// sagittal slices in the top, front and side views, as Slicer's layout does; a raw volume
// keeps the scene there (the assignment's views of the modelling scene), its voxel planes one
// click away in each view's selector.
core::SliceState freshSlices(const core::Volume& volume) {
    core::SliceState slices;
    if (volume.patient()) {
        slices.views = {core::SliceViewChoice{core::SliceAxis::Axial, {}},
                        core::SliceViewChoice{core::SliceAxis::Coronal, {}},
                        core::SliceViewChoice{core::SliceAxis::Sagittal, {}}};
    }
    return slices;
}

// Every edit is a snapshot pair: scenes hold a few dozen small nodes and a transfer function is
// 4 kB, so copying the whole state is cheap, and undo is then exact whatever the edit was (a
// deleted subtree comes back whole, with its ids). Successive commands with equal merge keys
// (one drag, one stroke) merge into one step.
template <class State>
class SnapshotCommand : public QUndoCommand {
public:
    using Restore = std::function<void(const State&)>;

    SnapshotCommand(const QString& text, State before, State after, MergeKey mergeKey,
                    Restore restore)
        : QUndoCommand(text),
          m_before(std::move(before)),
          m_after(std::move(after)),
          m_mergeKey(mergeKey),
          m_restore(std::move(restore)) {}

    void undo() override { m_restore(m_before); }
    void redo() override { m_restore(m_after); }
    int id() const override { return m_mergeKey.isNone() ? -1 : kCommandId<State>; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* same = dynamic_cast<const SnapshotCommand*>(other);
        if (!same || !m_mergeKey.mergesWith(same->m_mergeKey)) {
            return false;
        }
        m_after = same->m_after;
        return true;
    }

private:
    State m_before, m_after;
    MergeKey m_mergeKey;
    Restore m_restore;
};

}  // namespace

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

void SceneDocument::apply(const QString& text, core::Scene after, MergeKey mergeKey) {
    m_undoStack.push(
        new SnapshotCommand<core::Scene>(text, m_scene, std::move(after), mergeKey,
                                         [this](const core::Scene& scene) { restore(scene); }));
}

void SceneDocument::restore(const core::Scene& scene) {
    m_scene = scene;
    // Drop a selection whose node is gone before anyone hears of the new scene, so that no
    // listener looks up a node that no longer exists.
    const bool selectionLost = m_selected != core::kNoNode && !m_scene.contains(m_selected);
    if (selectionLost) {
        m_selected = core::kNoNode;
    }
    emit sceneChanged();
    if (selectionLost) {
        emit selectionChanged(m_selected);
    }
}

core::NodeId SceneDocument::addNode(core::NodeKind kind, const QString& name,
                                    const core::Transform& transform) {
    core::Scene after = m_scene;
    const core::NodeId id = after.add(kind, name.toStdString(), core::kNoNode, transform);
    apply(tr("Add %1").arg(name), std::move(after));
    select(id);
    return id;
}

void SceneDocument::removeNode(core::NodeId id) {
    if (!m_scene.contains(id)) {
        return;
    }
    core::Scene after = m_scene;
    after.remove(id);
    apply(tr("Delete %1").arg(nameOf(id)), std::move(after));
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
    apply(tr("Duplicate %1").arg(QString::fromStdString(original.name)), std::move(after));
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
    apply(tr("Move %1").arg(nameOf(id)), std::move(after), mergeKey);
}

void SceneDocument::setMaterial(core::NodeId id, const core::Material& material,
                                MergeKey mergeKey) {
    if (!m_scene.contains(id) || m_scene.node(id).material == material) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).material = material;
    apply(tr("Change material of %1").arg(nameOf(id)), std::move(after), mergeKey);
}

void SceneDocument::rename(core::NodeId id, const QString& name) {
    if (!m_scene.contains(id) || name.isEmpty() || m_scene.node(id).name == name.toStdString()) {
        return;
    }
    core::Scene after = m_scene;
    after.node(id).name = name.toStdString();
    apply(tr("Rename to %1").arg(name), std::move(after));
}

bool SceneDocument::reparent(core::NodeId id, core::NodeId newParent, int index) {
    core::Scene after = m_scene;
    if (!m_scene.contains(id) || !after.reparent(id, newParent, index)) {
        return false;
    }
    apply(tr("Move %1 in the tree").arg(nameOf(id)), std::move(after));
    return true;
}

core::NodeId SceneDocument::volumeNode() const {
    for (const core::NodeId id : m_scene.depthFirst()) {
        if (m_scene.node(id).kind == core::NodeKind::Volume) {
            return id;
        }
    }
    return core::kNoNode;
}

std::optional<core::PickHit> SceneDocument::pick(const core::Ray& worldRay) const {
    const core::NodeId node = volumeNode();
    if (!m_loaded.volume || node == core::kNoNode) {
        return core::pick(m_scene, worldRay);  // a volume node without data: its box
    }
    const core::Volume& volume = *m_loaded.volume;
    const core::VolumeScene volumeScene{volume, m_shownFunction, valueDomain(),
                                        m_scene.worldMatrix(node)};
    const core::VisibleVolume visible{node, [&](const core::Ray& ray) {
                                          return core::visibleDistance(
                                              volumeScene, m_renderSettings, ray, kPickOpacity);
                                      }};
    return core::pick(m_scene, worldRay, &visible);
}

std::optional<double> SceneDocument::valueShownAlong(const core::Ray& worldRay) const {
    const core::NodeId node = volumeNode();
    if (!m_loaded.volume || node == core::kNoNode) {
        return std::nullopt;
    }
    const core::Volume& volume = *m_loaded.volume;
    const core::VolumeScene volumeScene{volume, m_shownFunction, valueDomain(),
                                        m_scene.worldMatrix(node)};
    const std::optional<float> stored =
        core::halfOpacityValue(volumeScene, m_renderSettings, worldRay);
    return stored ? std::optional<double>(volume.units().value(*stored)) : std::nullopt;
}

core::ViewFrame SceneDocument::viewFrame() const {
    core::ViewFrame frame;
    frame.scene = m_scene;
    frame.selected = m_selected;
    frame.volumeNode = volumeNode();
    frame.volume = {m_loaded.volume, m_loaded.gradients, m_loaded.bricks, m_volumeVersion};
    frame.transferFunction = m_shownFunction;
    frame.transferVersion = m_transferVersion;
    frame.valueDomain = valueDomain();
    frame.settings = m_renderSettings;
    return frame;
}

void SceneDocument::setVolume(LoadedVolume loaded, VolumeArrival arrival) {
    const glm::vec3 extent = loaded.volume->normalizedExtent();
    const std::string name = QFileInfo(loaded.source).completeBaseName().toStdString();
    m_volumeSource = loaded.source;
    m_volumeSeries = loaded.series;
    m_loaded = std::move(loaded);
    ++m_volumeVersion;
    const bool shownChanged = updateShownFunction();
    const bool fresh = arrival == VolumeArrival::Fresh;
    if (fresh) {
        m_slices = freshSlices(*m_loaded.volume);  // the views hear of it with the volume
    }
    emit volumeChanged();
    if (shownChanged) {
        emit transferFunctionChanged();  // after the volume: listeners see the new data
    }
    if (fresh) {
        restoreSlices(m_slices);
    }
    const core::NodeId existing = volumeNode();
    if (!fresh && existing != core::kNoNode && m_scene.node(existing).boxExtent == extent) {
        return;  // the same box: reopening a scene's volume changes nothing in the scene
    }
    core::Scene after = m_scene;
    core::NodeId id = existing;
    if (id == core::kNoNode) {
        id = after.add(core::NodeKind::Volume, name);
    } else {
        after.node(id).name = name;
    }
    after.node(id).boxExtent = extent;
    const QString text = tr("Open volume %1").arg(QString::fromStdString(name));
    if (!fresh) {
        apply(text, std::move(after));
        select(id);
        return;
    }
    // Another volume, not the scene's: nothing of the last one's placement or function fits
    // it; a patient volume stands in its patient orientation (contracts section 5) and starts
    // with the automatic function of its histogram (`--tf auto`), its first picture, rather
    // than the ramp's grey fog. It is part of the opening, not a step after it: one undo step
    // brings back the scene as it was before, a startup volume has it as its unedited state,
    // and Reset (or the gallery's ramp) gives the ramp.
    after.node(id).transform = core::patientNodeTransform(*m_loaded.volume);
    m_undoStack.beginMacro(text);
    apply(text, std::move(after));
    setTransferState({automaticFunction(*m_loaded.volume, &m_loaded.histogram), std::nullopt, {}},
                     text);
    m_undoStack.endMacro();
    select(id);
}

core::ValueDomain SceneDocument::valueDomain() const {
    if (!m_loaded.volume) {
        return {};
    }
    const core::Volume& volume = *m_loaded.volume;
    return m_transfer.range ? core::domainForDataRange(*m_transfer.range, volume.units())
                            : core::defaultValueDomain(volume);
}

core::DataRange SceneDocument::transferRange() const {
    if (m_transfer.range) {
        return *m_transfer.range;
    }
    const core::DataUnits units = m_loaded.volume ? m_loaded.volume->units() : core::DataUnits{};
    return core::dataRangeOf(valueDomain(), units);
}

void SceneDocument::setTransferFunction(const core::TransferFunction& function, const QString& text,
                                        MergeKey mergeKey) {
    if (function == m_transfer.function) {
        return;
    }
    TransferState after = m_transfer;
    after.function = function;
    m_undoStack.push(new SnapshotCommand<TransferState>(
        text, m_transfer, std::move(after), mergeKey,
        [this](const TransferState& state) { restoreTransferState(state); }));
}

void SceneDocument::setTransferState(const TransferState& state, const QString& text) {
    if (state == m_transfer) {
        return;
    }
    m_undoStack.push(new SnapshotCommand<TransferState>(
        text, m_transfer, state, {}, [this](const TransferState& s) { restoreTransferState(s); }));
}

void SceneDocument::addTransferPeak(double dataValue, const glm::vec4& colour, double width) {
    const core::DataRange range = transferRange();
    TransferState after = m_transfer;
    after.peaks.push_back({dataValue,
                           std::max(width, core::kMinPeakWidthFraction * (range.high - range.low)),
                           glm::clamp(colour, 0.0f, 1.0f)});
    setTransferState(after, tr("Add a peak at %1").arg(dataValue, 0, 'g', 5));
}

void SceneDocument::setTransferPeak(std::size_t index, core::TransferPeak peak, MergeKey mergeKey) {
    if (index >= m_transfer.peaks.size()) {
        return;
    }
    const core::DataRange range = transferRange();
    peak.width = std::max(peak.width, core::kMinPeakWidthFraction * (range.high - range.low));
    peak.colour = glm::clamp(peak.colour, 0.0f, 1.0f);
    if (peak == m_transfer.peaks[index]) {
        return;
    }
    TransferState after = m_transfer;
    after.peaks[index] = peak;
    m_undoStack.push(new SnapshotCommand<TransferState>(
        tr("Change the peak at %1").arg(m_transfer.peaks[index].centre, 0, 'g', 5), m_transfer,
        std::move(after), mergeKey,
        [this](const TransferState& state) { restoreTransferState(state); }));
}

void SceneDocument::removeTransferPeak(std::size_t index) {
    if (index >= m_transfer.peaks.size()) {
        return;
    }
    TransferState after = m_transfer;
    after.peaks.erase(after.peaks.begin() + std::ptrdiff_t(index));
    setTransferState(after,
                     tr("Remove the peak at %1").arg(m_transfer.peaks[index].centre, 0, 'g', 5));
}

void SceneDocument::restoreTransferFunction(const core::TransferFunction& function) {
    restoreTransferState({function, m_transfer.range, m_transfer.peaks});
}

void SceneDocument::restoreTransferState(const TransferState& state) {
    m_transfer = state;
    m_shownFunction = core::applyPeaks(m_transfer.function, m_transfer.peaks, transferRange());
    ++m_transferVersion;
    emit transferFunctionChanged();
}

bool SceneDocument::updateShownFunction() {
    core::TransferFunction shown =
        core::applyPeaks(m_transfer.function, m_transfer.peaks, transferRange());
    if (shown == m_shownFunction) {
        return false;
    }
    m_shownFunction = shown;
    ++m_transferVersion;
    return true;
}

void SceneDocument::setRenderSettings(const core::RenderSettings& settings, MergeKey mergeKey) {
    if (settings == m_renderSettings) {
        return;
    }
    m_undoStack.push(new SnapshotCommand<core::RenderSettings>(
        tr("Change the render settings"), m_renderSettings, settings, mergeKey,
        [this](const core::RenderSettings& s) { restoreRenderSettings(s); }));
}

void SceneDocument::setGradientOpacity(const core::GradientOpacity& function, const QString& text,
                                       MergeKey mergeKey) {
    core::RenderSettings settings = m_renderSettings;
    settings.gradientOpacity = function;
    if (settings == m_renderSettings) {
        return;
    }
    m_undoStack.push(new SnapshotCommand<core::RenderSettings>(
        text, m_renderSettings, settings, mergeKey,
        [this](const core::RenderSettings& s) { restoreRenderSettings(s); }));
}

void SceneDocument::restoreRenderSettings(const core::RenderSettings& settings) {
    m_renderSettings = settings;
    emit renderSettingsChanged();
}

core::WindowLevel SceneDocument::sliceWindow() const {
    if (m_slices.display.window) {
        return *m_slices.display.window;
    }
    return m_loaded.volume ? core::robustWindowLevel(*m_loaded.volume, m_loaded.histogram)
                           : core::WindowLevel{};
}

void SceneDocument::setSliceDisplay(const core::SliceDisplay& display, MergeKey mergeKey) {
    if (display == m_slices.display) {
        return;
    }
    const QString text = display.window == m_slices.display.window
                             ? tr("Show the slices through the transfer function")
                             : tr("Change the slice window");
    m_undoStack.push(new SnapshotCommand<core::SliceDisplay>(
        text, m_slices.display, display, mergeKey,
        [this](const core::SliceDisplay& d) { restoreSliceDisplay(d); }));
}

void SceneDocument::restoreSliceDisplay(const core::SliceDisplay& display) {
    m_slices.display = display;
    emit sliceDisplayChanged();
}

void SceneDocument::setSliceView(std::size_t view, const core::SliceViewChoice& choice) {
    if (view >= m_slices.views.size() || m_slices.views[view] == choice) {
        return;
    }
    m_slices.views[view] = choice;
    emit sliceViewsChanged();
}

void SceneDocument::setCrosshair(glm::dvec3 patient) {
    m_slices.crosshair = patient;
    emit crosshairChanged();
}

bool SceneDocument::showsSlices() const {
    return m_loaded.volume && std::any_of(m_slices.views.begin(), m_slices.views.end(),
                                          [](const auto& view) { return view.axis.has_value(); });
}

void SceneDocument::restoreSlices(const core::SliceState& slices) {
    m_slices = slices;
    emit sliceDisplayChanged();
    emit sliceViewsChanged();
    emit crosshairChanged();
}

void SceneDocument::clear() {
    m_undoStack.clear();
    restore(core::Scene());
    // With the history gone nothing can bring the volume node back: the data goes too (and
    // with it, at the next frame, the GPU copy).
    dropVolumeData();
    m_volumeSource.clear();
    m_volumeSeries.clear();
    // A new scene starts as the application does: the ramp and the default settings.
    if (m_transfer != TransferState()) {
        restoreTransferState({});
    }
    if (m_renderSettings != core::RenderSettings()) {
        restoreRenderSettings(core::RenderSettings());
    }
    restoreSlices(core::SliceState());
    setFilePath({});
}

void SceneDocument::dropVolumeData() {
    if (m_loaded.volume) {
        m_loaded = {};
        ++m_volumeVersion;
        const bool shownChanged = updateShownFunction();
        emit volumeChanged();
        if (shownChanged) {
            emit transferFunctionChanged();
        }
    }
}

void SceneDocument::load(const QString& path, std::vector<core::ViewCamera>* views,
                         std::optional<core::VolumeState>* volume) {
    core::SceneDocument loaded = core::readScene(path.toStdString());
    // Before anyone hears of the new scene: its volume node must never show the last scene's
    // data, neither while its own volume loads nor after that load failed.
    dropVolumeData();
    m_volumeSource.clear();
    m_volumeSeries.clear();
    m_undoStack.clear();
    restore(loaded.scene);
    if (loaded.volume) {
        // A relative path in a scene file is relative to the scene file's folder.
        QString source = QString::fromStdString(loaded.volume->source);
        if (!source.startsWith("phantom:") && QFileInfo(source).isRelative()) {
            source = QFileInfo(path).absoluteDir().filePath(source);
        }
        m_volumeSource = source;
        m_volumeSeries = QString::fromStdString(loaded.volume->series);
        loaded.volume->source = source.toStdString();
        restoreTransferState({loaded.volume->transferFunction, loaded.volume->transferRange,
                              loaded.volume->transferPeaks});
        restoreRenderSettings(loaded.volume->settings);
    }
    // The views show the scene's slices once its volume has loaded (volumeChanged).
    restoreSlices(loaded.volume ? loaded.volume->slices : core::SliceState());
    if (views) {
        *views = std::move(loaded.views);
    }
    if (volume) {
        *volume = std::move(loaded.volume);
    }
    setFilePath(path);
}

void SceneDocument::save(const QString& path, const std::vector<core::ViewCamera>& views) {
    core::SceneDocument document{m_scene, views, std::nullopt};
    // The volume's path even when its data did not load (volumeSource()): a re-save must not
    // silently drop it.
    if (!m_volumeSource.isEmpty() && volumeNode() != core::kNoNode) {
        // Files are stored relative to the scene's folder, so a scene and its data can move
        // together (results/ refers to ../../shared/data this way).
        QString source = m_volumeSource;
        if (!source.startsWith("phantom:")) {
            source = QFileInfo(path).absoluteDir().relativeFilePath(
                QFileInfo(source).absoluteFilePath());
        }
        // The base and the peaks apart, so that the peaks can still be dragged after reopening.
        document.volume = core::VolumeState{source.toStdString(), m_transfer.function,
                                            m_renderSettings,     m_volumeSeries.toStdString(),
                                            m_transfer.range,     m_slices,
                                            m_transfer.peaks};
    }
    core::writeScene(path.toStdString(), document);
    m_undoStack.setClean();
    setFilePath(path);
}

void SceneDocument::setFilePath(const QString& path) {
    m_filePath = path;
    emit filePathChanged(path);
}

}  // namespace voxscope::ui
