// The document's volumes: their arrival, and the scene files that name them.
#include <QDir>
#include <QFileInfo>

#include "core/scene/patient_placement.h"
#include "ui/document/scene_document.h"
#include "ui/document/volume_facts.h"

namespace voxscope::ui {

namespace {

core::NodeId firstVolumeNode(const core::Scene& scene) {
    for (const core::NodeId id : scene.depthFirst()) {
        if (scene.node(id).kind == core::NodeKind::Volume) {
            return id;
        }
    }
    return core::kNoNode;
}

}  // namespace

core::NodeId SceneDocument::volumeNode() const { return firstVolumeNode(m_scene); }

void SceneDocument::setVolume(LoadedVolume loaded, VolumeArrival arrival) {
    const glm::vec3 extent = loaded.volume->normalizedExtent();
    const std::string name = volumeName(loaded.source).toStdString();
    const QString text = tr("Open volume %1").arg(QString::fromStdString(name));
    const core::NodeId existing = volumeNode();
    const bool fresh = arrival == VolumeArrival::Fresh;
    if (!fresh && existing != core::kNoNode) {
        fillLayer(existing, std::move(loaded));
        if (m_scene.node(existing).boxExtent != extent) {  // the file changed since the save
            core::Scene after = m_scene;
            after.node(existing).name = name;
            after.node(existing).boxExtent = extent;
            editScene(text, std::move(after));
            select(existing);
        }
        return;
    }
    LayeredScene after{m_scene, m_layers, core::kNoNode};
    core::NodeId id = existing;
    if (id == core::kNoNode) {
        id = after.scene.add(core::NodeKind::Volume, name);
    } else {
        after.scene.node(id).name = name;
    }
    after.scene.node(id).boxExtent = extent;
    if (fresh) {
        // Nothing of the last volume's placement fits this one: a patient volume stands in its
        // patient orientation (contracts section 5).
        after.scene.node(id).transform = core::patientNodeTransform(*loaded.volume);
        after.layers.put(freshLayer(id, std::move(loaded), layer().settings));
    } else {
        VolumeLayer kept = layer();  // the function and settings shown so far stay
        kept.node = id;
        kept.source = loaded.source;
        kept.series = loaded.series;
        kept.data = std::move(loaded);
        after.layers.put(std::move(kept));
    }
    after.active = id;
    // One step that holds both layers: undo brings back the volume this one replaced, data and
    // all, so that what is shown and what a save writes are always one volume's.
    editLayers(text, std::move(after));
    select(id);
}

void SceneDocument::fillLayer(core::NodeId node, LoadedVolume loaded) {
    const VolumeLayer before = layer();
    if (!m_layers.find(node)) {
        VolumeLayer kept = layer();  // a volume node that its scene gave no state
        kept.node = node;
        m_layers.put(std::move(kept));
    }
    VolumeLayer& target = layerAt(node);
    target.source = loaded.source;
    target.series = loaded.series;
    target.data = std::move(loaded);
    settle(before);
}

void SceneDocument::setStartingLook(const TransferState& transfer,
                                    const core::RenderSettings& settings) {
    if (m_undoStack.count() > 0) {
        // The user was quicker than the load: then it is an edit like theirs.
        const QString text = tr("Apply the command line's transfer function");
        m_undoStack.beginMacro(text);
        setTransferState(transfer, text);
        setRenderSettings(settings);
        m_undoStack.endMacro();
        return;
    }
    const VolumeLayer before = layer();
    VolumeLayer& active = layerAt(m_active);
    active.transfer = transfer;
    active.settings = settings;
    settle(before);
}

void SceneDocument::clear() {
    m_undoStack.clear();
    // With the history gone nothing can bring a volume node back: the data goes too (and with
    // it, at the next frame, the GPU copy). A new scene starts as the application does: the
    // ramp and the default settings.
    replaceState(core::Scene(), {}, {}, core::kNoNode);
    setFilePath({});
}

void SceneDocument::load(const QString& path, std::vector<core::ViewCamera>* views,
                         std::optional<core::VolumeState>* volume) {
    core::SceneFileContents loaded = core::readScene(path.toStdString());
    m_undoStack.clear();
    // The scene's layer starts without data: its volume node must never show the last scene's
    // data, neither while its own volume loads nor after that load failed.
    VolumeLayers layers;
    VolumeLayer standing = m_standing;
    standing.slices = {};
    if (loaded.volume) {
        // A relative path in a scene file is relative to the scene file's folder.
        QString source = QString::fromStdString(loaded.volume->source);
        if (!source.startsWith("phantom:") && QFileInfo(source).isRelative()) {
            source = QFileInfo(path).absoluteDir().filePath(source);
        }
        loaded.volume->source = source.toStdString();
        const core::VolumeState& state = *loaded.volume;
        const core::NodeId node = firstVolumeNode(loaded.scene);
        VolumeLayer layer{node,
                          source,
                          QString::fromStdString(state.series),
                          {},
                          {state.transferFunction, state.transferRange, state.transferPeaks},
                          state.settings,
                          state.slices};
        if (node != core::kNoNode) {
            layers.put(std::move(layer));
        } else {
            standing = std::move(layer);
        }
    }
    replaceState(loaded.scene, std::move(layers), std::move(standing), core::kNoNode);
    if (views) {
        *views = std::move(loaded.views);
    }
    if (volume) {
        *volume = std::move(loaded.volume);
    }
    setFilePath(path);
}

void SceneDocument::save(const QString& path, const std::vector<core::ViewCamera>& views) {
    core::SceneFileContents contents{m_scene, views, std::nullopt};
    const VolumeLayer& volume = layer();
    // The volume's path even when its data did not load: a re-save must not silently drop it.
    if (!volume.source.isEmpty() && volumeNode() != core::kNoNode) {
        // Files are stored relative to the scene's folder, so a scene and its data can move
        // together (results/ refers to ../../shared/data this way).
        QString source = volume.source;
        if (!source.startsWith("phantom:")) {
            source = QFileInfo(path).absoluteDir().relativeFilePath(
                QFileInfo(source).absoluteFilePath());
        }
        // The base and the peaks apart, so that the peaks can still be dragged after reopening.
        contents.volume = core::VolumeState{source.toStdString(),  volume.transfer.function,
                                            volume.settings,       volume.series.toStdString(),
                                            volume.transfer.range, volume.slices,
                                            volume.transfer.peaks};
    }
    core::writeScene(path.toStdString(), contents);
    m_undoStack.setClean();
    setFilePath(path);
}

void SceneDocument::setFilePath(const QString& path) {
    m_filePath = path;
    emit filePathChanged(path);
}

}  // namespace voxscope::ui
