#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>

#include "core/io/scene_io.h"
#include "core/scene/picking.h"
#include "core/scene/render_settings.h"
#include "core/scene/scene.h"
#include "core/scene/view_frame.h"
#include "core/transfer/transfer_function.h"
#include "core/transfer/transfer_peaks.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/histogram.h"
#include "core/volume/slice_state.h"
#include "core/volume/volume.h"
#include "ui/document/merge_key.h"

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
    /// A copy the GPU can hold (ui/loading/volume_fit.h) has the box-filter factors it was made
    /// with and the source's dims; a volume as loaded has factors (1, 1, 1).
    glm::ivec3 factors{1};
    glm::ivec3 sourceDims{0};
    bool isDownsampled() const { return factors != glm::ivec3(1); }
};

/// The transfer function with the data-unit range its 256 entries cover (contracts section 5);
/// no range: the volume's default ([min, max], or [0, 255] for 8-bit raw files). `function` is
/// the base that freehand strokes, Smooth and presets edit; the peaks (issue 19) lie over it
/// as objects that can be dragged, and the views get the two flattened (core::applyPeaks).
struct TransferState {
    core::TransferFunction function;
    std::optional<core::DataRange> range;
    core::TransferPeaks peaks;
    bool operator==(const TransferState&) const = default;
};

/// The open scene: the node tree, the selection, the volume with its transfer function and
/// render settings, the undo stack and the file it came from. Every edit goes through here as
/// an undoable command, and every view listens to its signals.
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
    const LoadedVolume& loadedVolume() const { return m_loaded; }
    /// The volume the scene refers to, as a raw file's absolute path or phantom:NAME[:N]: the
    /// loaded volume's source, or, while a scene's own volume has not loaded (failed, declined
    /// or still loading), the one its file names. Saving writes it, so that a re-save does not
    /// drop a volume that could not be read this time. Empty for none.
    const QString& volumeSource() const { return m_volumeSource; }
    const QString& volumeSeries() const { return m_volumeSeries; }
    /// The scene's volume node, or kNoNode.
    core::NodeId volumeNode() const;
    /// How a loaded volume enters the document.
    enum class VolumeArrival {
        Fresh,    // opened alone: in patient placement, with the automatic transfer function
        AsSaved,  // a scene's own volume: its node, transfer function and settings stay
    };
    /// Takes a newly loaded volume: the existing volume node gets its extent (and name), or a
    /// node is added. The node change is undoable (one step with the reset of a fresh
    /// volume's transform and transfer function); the data itself stays loaded.
    void setVolume(LoadedVolume loaded, VolumeArrival arrival = VolumeArrival::AsSaved);
    /// Bumped whenever the data changes, so GPU copies know when to upload again.
    quint64 volumeVersion() const { return m_volumeVersion; }

    /// What the views show and a saved file holds: the base with the peaks laid over it.
    const core::TransferFunction& transferFunction() const { return m_shownFunction; }
    /// The entries under the peaks, which freehand strokes and Smooth edit.
    const core::TransferFunction& baseTransferFunction() const { return m_transfer.function; }
    const core::TransferPeaks& transferPeaks() const { return m_transfer.peaks; }
    const TransferState& transferState() const { return m_transfer; }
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
    /// For the undo commands only.
    void restoreTransferFunction(const core::TransferFunction& function);
    void restoreTransferState(const TransferState& state);

    const core::RenderSettings& renderSettings() const { return m_renderSettings; }
    /// Undoable, so the scene counts as modified (and File > Save keeps the change); successive
    /// edits with equal keys (the steps of one spin box) are one step.
    void setRenderSettings(const core::RenderSettings& settings, MergeKey mergeKey = {});
    /// For the undo commands and for loading only.
    void restoreRenderSettings(const core::RenderSettings& settings);
    /// The render settings with this gradient opacity, as one undoable edit named `text`;
    /// successive edits with equal keys (one stroke in its editor) are one step.
    void setGradientOpacity(const core::GradientOpacity& function, const QString& text,
                            MergeKey mergeKey = {});

    /// What the slice views show (issue 17): the display, the crosshair, each 2D view's slice.
    const core::SliceState& slices() const { return m_slices; }
    /// The window the slice views use: the display's, or the automatic one of the volume's
    /// histogram (core::robustWindowLevel).
    core::WindowLevel sliceWindow() const;
    /// Undoable like the render settings; successive edits with equal keys (one drag) are one
    /// step.
    void setSliceDisplay(const core::SliceDisplay& display, MergeKey mergeKey = {});
    /// For the undo commands only.
    void restoreSliceDisplay(const core::SliceDisplay& display);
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

    /// For the undo commands only: replaces the scene wholesale.
    void restore(const core::Scene& scene);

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
    /// Pushes the command from the current scene to `after`. Build `text` before the call (an
    /// argument that reads `after` could see it already moved into the parameter).
    void apply(const QString& text, core::Scene after, MergeKey mergeKey = {});
    QString nameOf(core::NodeId id) const;  // in the current scene
    void setFilePath(const QString& path);
    void dropVolumeData();
    /// Flattens the base and the peaks over the current range into m_shownFunction (a new
    /// volume moves the default range under the peaks); true where that changed it, and the
    /// caller then emits transferFunctionChanged once the rest of its change is in place.
    bool updateShownFunction();
    /// Every part of the slice state at once (a load, a fresh volume), with their signals.
    void restoreSlices(const core::SliceState& slices);

    core::Scene m_scene;
    core::NodeId m_selected = core::kNoNode;
    LoadedVolume m_loaded;
    QString m_volumeSource;
    QString m_volumeSeries;  // with m_volumeSource: the DICOM series, when one was chosen
    quint64 m_volumeVersion = 0;
    TransferState m_transfer;
    core::TransferFunction m_shownFunction;  // m_transfer flattened (transferFunction())
    quint64 m_transferVersion = 1;
    core::RenderSettings m_renderSettings;
    core::SliceState m_slices;
    QUndoStack m_undoStack;
    QString m_filePath;
};

}  // namespace voxscope::ui
