#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>

#include "core/io/scene_io.h"
#include "core/scene/picking.h"
#include "core/scene/view_frame.h"
#include "ui/document/merge_key.h"
#include "ui/document/volume_layer.h"

namespace voxscope::ui {

template <class Owner, class Part>
class SnapshotCommand;

/// The open scene: the node tree, the selection, one VolumeLayer per volume node (its data,
/// transfer function, render settings and slices), the undo stack and the file it came from.
/// Every edit goes through here as an undoable command, and every view listens to its signals.
/// The views see one volume, the active layer: the one of the scene's volume node; while the
/// scene has none, the layer of the node last removed (undo brings the node back to it); with
/// neither, a standing layer that the panels edit and from which a volume opened next takes
/// the user's drawing settings.
class SceneDocument : public QObject {
    Q_OBJECT

public:
    explicit SceneDocument(QObject* parent = nullptr);

    const core::Scene& scene() const { return m_scene; }
    core::NodeId selected() const { return m_selected; }
    QUndoStack& undoStack() { return m_undoStack; }
    const QString& filePath() const { return m_filePath; }
    bool isModified() const { return !m_undoStack.isClean(); }

    void select(core::NodeId id);

    /// Undoable edits. `text` names the command in the Edit menu.
    core::NodeId addNode(core::NodeKind kind, const QString& name,
                         const core::Transform& transform = {});
    void removeNode(core::NodeId id);
    core::NodeId duplicateNode(core::NodeId id);
    /// Successive edits with equal keys (ui/document/merge_key.h) merge into one undo step (a
    /// drag); the default key never merges.
    void setTransform(core::NodeId id, const core::Transform& transform, MergeKey mergeKey = {});
    void setMaterial(core::NodeId id, const core::Material& material, MergeKey mergeKey = {});
    void rename(core::NodeId id, const QString& name);
    bool reparent(core::NodeId id, core::NodeId newParent, int index);

    /// The volume data (one volume at a time); volume is null before the first load, and from
    /// the opening of a scene until its own volume has loaded (never another scene's data).
    const LoadedVolume& loadedVolume() const { return layer().data; }
    /// The volume the scene refers to, as a raw file's absolute path or phantom:NAME[:N]: the
    /// loaded volume's source, or, while a scene's own volume has not loaded (failed, declined
    /// or still loading), the one its file names. Saving writes it, so that a re-save does not
    /// drop a volume that could not be read this time. Empty for none.
    const QString& volumeSource() const { return layer().source; }
    const QString& volumeSeries() const { return layer().series; }
    /// The scene's volume node, or kNoNode.
    core::NodeId volumeNode() const;
    /// How a loaded volume enters the document.
    enum class VolumeArrival {
        Fresh,    // opened alone: in patient placement, with the automatic transfer function
        AsSaved,  // a scene's own volume: its node, transfer function and settings stay
    };
    /// Takes a newly loaded volume: the existing volume node gets its extent (and name), or a
    /// node is added. A fresh volume gets a layer of its own (freshLayer) and its patient
    /// placement, in one undo step that holds the layer it replaced, data and all: undo brings
    /// the previous volume back whole, redo this one. A scene's own volume fills the scene's
    /// layer without a step (its box changed since the scene was saved: one step for that).
    void setVolume(LoadedVolume loaded, VolumeArrival arrival = VolumeArrival::AsSaved);
    /// Bumped whenever the data changes, so GPU copies know when to upload again.
    quint64 volumeVersion() const { return m_volumeVersion; }

    /// What the views show and a saved file holds: the base with the peaks laid over it.
    const core::TransferFunction& transferFunction() const { return m_shownFunction; }
    /// The entries under the peaks, which freehand strokes and Smooth edit.
    const core::TransferFunction& baseTransferFunction() const { return layer().transfer.function; }
    const core::TransferPeaks& transferPeaks() const { return layer().transfer.peaks; }
    const TransferState& transferState() const { return layer().transfer; }
    /// The raw stored values the function's entries span: the range turned into the volume's
    /// storage, or its default domain ([0, 255] without a volume).
    core::ValueDomain valueDomain() const;
    /// The data-unit range the entries cover (the default range where none was set).
    core::DataRange transferRange() const;
    /// Sets the base; undoable; successive edits with equal keys (one mouse stroke) are one
    /// step. The range and the peaks stay.
    void setTransferFunction(const core::TransferFunction& function, const QString& text,
                             MergeKey mergeKey = {});
    /// Function and range together, as one undo step.
    void setTransferState(const TransferState& state, const QString& text);
    /// One undoable edit: a Gaussian peak centred on `dataValue` (data units), of the given
    /// colour (alpha: the peak's opacity) and standard deviation `width` (data units), laid over
    /// the function as core::applyPeaks says. Costs the views one transfer-function upload.
    void addTransferPeak(double dataValue, const glm::vec4& colour, double width);
    /// Peak `index` changed (a drag of its handle: successive edits with equal keys are one
    /// step); its width is kept at least kMinPeakWidthFraction of the range.
    void setTransferPeak(std::size_t index, core::TransferPeak peak, MergeKey mergeKey = {});
    /// One undoable edit; nothing for an index out of range.
    void removeTransferPeak(std::size_t index);
    quint64 transferVersion() const { return m_transferVersion; }

    const core::RenderSettings& renderSettings() const { return layer().settings; }
    /// Undoable, so the scene counts as modified (and File > Save keeps the change); successive
    /// edits with equal keys (the steps of one spin box) are one step.
    void setRenderSettings(const core::RenderSettings& settings, MergeKey mergeKey = {});
    /// The active volume's transfer function and settings as its unedited state, without an
    /// undo step (the command line's --tf once the startup volume is in). Only while the undo
    /// history is empty: a step in it could not bring back what this replaces.
    void setStartingLook(const TransferState& transfer, const core::RenderSettings& settings);
    /// The render settings with this gradient opacity, as one undoable edit named `text`;
    /// successive edits with equal keys (one stroke in its editor) are one step.
    void setGradientOpacity(const core::GradientOpacity& function, const QString& text,
                            MergeKey mergeKey = {});

    /// What the slice views show: the display, the crosshair, each 2D view's slice.
    const core::SliceState& slices() const { return layer().slices; }
    /// The window the slice views use: the display's, or the automatic one of the volume's
    /// histogram (core::robustWindowLevel).
    core::WindowLevel sliceWindow() const;
    /// Undoable like the render settings; successive edits with equal keys (one drag) are one
    /// step.
    void setSliceDisplay(const core::SliceDisplay& display, MergeKey mergeKey = {});
    /// Navigation, like the cameras: not undoable, saved with the scene. `view` counts the 2D
    /// views (0 top, 1 front, 2 side).
    void setSliceView(std::size_t view, const core::SliceViewChoice& choice);
    /// The crosshair's patient point (mm); every slice view then shows the slice through it.
    void setCrosshair(glm::dvec3 patient);
    /// Whether any 2D view shows a slice of a loaded volume.
    bool showsSlices() const;

    /// What a click along this world ray selects: the nearest primitive, or the volume where
    /// it is visible (its opacity along the ray reaches kPickOpacity), as the picture shows it.
    std::optional<core::PickHit> pick(const core::Ray& worldRay) const;
    /// The value (data units) a world ray through the volume shows most, where a click adds a
    /// transfer-function peak (core::halfOpacityValue); none without a volume or off its box.
    std::optional<double> valueShownAlong(const core::Ray& worldRay) const;
    /// Opacity at which a ray counts as having met the volume: a clear part of the picture.
    static constexpr float kPickOpacity = 0.25f;

    /// What a view draws of the document as it is now: the scene, the selection, the volume
    /// with its transfer function and settings (the view adds its camera and size).
    core::ViewFrame viewFrame() const;

    /// File > New: an empty scene, no undo history, no volume data, the default transfer
    /// function and render settings.
    void clear();
    /// Throws core::InputError; the current scene is kept on failure. The volume's source (a
    /// relative path made absolute against the scene file's folder), transfer function and
    /// settings come back through `volume`: the caller loads its data. The previous volume's
    /// data is let go of either way.
    void load(const QString& path, std::vector<core::ViewCamera>* views,
              std::optional<core::VolumeState>* volume);
    /// Throws core::InputError; a failed save keeps the old file and the modified state.
    void save(const QString& path, const std::vector<core::ViewCamera>& views);

    /// The active layer (see the class comment), and every volume node's.
    const VolumeLayer& layer() const;
    const VolumeLayers& layers() const { return m_layers; }

signals:
    void sceneChanged();
    void volumeChanged();
    void transferFunctionChanged();
    void renderSettingsChanged();
    void sliceDisplayChanged();
    void sliceViewsChanged();
    void crosshairChanged();
    void selectionChanged(core::NodeId id);
    void filePathChanged(const QString& path);

private:
    template <class Owner, class Part>
    friend class SnapshotCommand;

    /// The parts of the state an undo step holds, each put back whole by its restorePart.
    /// A part of one layer names the layer's node (kNoNode: the standing layer).
    template <class Value>
    struct LayerPart {
        core::NodeId node = core::kNoNode;
        Value value;
        bool operator==(const LayerPart&) const = default;
    };
    /// An opening: the scene and every layer, data included, and which was active.
    struct LayeredScene {
        core::Scene scene;
        VolumeLayers layers;
        core::NodeId active = core::kNoNode;
    };

    /// The one place that pushes undo steps (snapshot_command.h): from `before` to `after`,
    /// merging into the previous step where both keys are equal and not none.
    template <class Part>
    void pushEdit(const QString& text, Part before, Part after, MergeKey mergeKey = {});
    /// The same for the scene, for the scene with its layers, and for one part of the active
    /// layer. Build `text` before the call (an argument that reads `after` could see it already
    /// moved into the parameter).
    void editScene(const QString& text, core::Scene after, MergeKey mergeKey = {});
    void editLayers(const QString& text, LayeredScene after);
    template <class Value>
    void editLayer(const QString& text, Value after, MergeKey mergeKey = {});

    void restorePart(const core::Scene& scene);
    void restorePart(const LayeredScene& state);
    void restorePart(const LayerPart<TransferState>& part);
    void restorePart(const LayerPart<core::RenderSettings>& part);
    void restorePart(const LayerPart<core::SliceDisplay>& part);

    /// The layer of `node` (kNoNode: the standing one), which must exist.
    VolumeLayer& layerAt(core::NodeId node);
    /// After any change of the scene or the layers: finds the active layer again and tells the
    /// views what differs from `before` (a copy of the active layer as it was).
    void settle(const VolumeLayer& before);
    /// The scene, its layers and the standing layer at once, with the signals of what changed
    /// (an undo step of an opening; New and Open, outside the undo history).
    void replaceState(core::Scene scene, VolumeLayers layers, VolumeLayer standing,
                      core::NodeId active);
    QString nameOf(core::NodeId id) const;  // in the current scene
    void setFilePath(const QString& path);
    /// The scene's own volume: into its layer, without an undo step.
    void fillLayer(core::NodeId node, LoadedVolume loaded);
    /// Flattens the active layer's base and peaks over its range into m_shownFunction (a new
    /// volume moves the default range under the peaks); true where that changed it.
    bool updateShownFunction();

    core::Scene m_scene;
    core::NodeId m_selected = core::kNoNode;
    VolumeLayers m_layers;
    VolumeLayer m_standing;
    core::NodeId m_active = core::kNoNode;  // the active layer's node; kNoNode: m_standing
    quint64 m_volumeVersion = 0;
    core::TransferFunction m_shownFunction;  // the active transfer flattened (transferFunction())
    quint64 m_transferVersion = 1;
    QUndoStack m_undoStack;
    QString m_filePath;
};

}  // namespace voxscope::ui
