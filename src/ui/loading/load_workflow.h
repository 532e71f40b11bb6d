#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <optional>

#include "render/gpu_limits.h"
#include "ui/document/scene_document.h"

class QProgressDialog;

namespace voxscope::ui {

class UserMessages;
class VolumeLoader;

/// The DICOM series a load reads.
struct SeriesPick {
    QString uid;     // empty: not DICOM, or the only series (or the one a file belongs to)
    int images = 0;  // the series' image files (0 when not DICOM)
};

/// Opening a volume, from the file to the document: the read on the loader's thread with a
/// progress dialog that can cancel, the question about a volume too large for the GPU and its
/// downsampled copy, the warning when it fails (the document keeps what it had), and the
/// startup volume that leaves no undo step. The window gives it the document, a way to ask the
/// GPU's limits and how to warn; it calls nobody back: volumeShown says when a volume arrived.
class LoadWorkflow : public QObject {
    Q_OBJECT

public:
    /// What the GPU can hold, asked before each load; nullopt where the views draw without a
    /// GPU or no GL context can be made: a volume is then taken as it is.
    using GpuLimitsQuery = std::function<std::optional<render::GpuLimits>()>;

    LoadWorkflow(SceneDocument& document, const UserMessages& messages, GpuLimitsQuery gpuLimits,
                 QObject* parent = nullptr);

    VolumeLoader* loader() const { return m_loader; }
    /// From the start of a load to its end, the questions it asks included.
    bool isRunning() const;

    /// A volume alone (a raw file or phantom:NAME[:N]). askFirst: confirm replacing the scene's
    /// volume, once the file has been read (a file that is no volume gets its error alone).
    /// Ignored while a load runs.
    void openVolume(const QString& source, bool askFirst = false);
    /// The volume the application starts with: once loaded it is the document's unedited
    /// state (no undo step, nothing to save).
    void openStartupVolume(const QString& source);
    /// The volume of the scene file `scene`, just opened: a failure names the scene, and while
    /// the document is unmodified the loaded volume leaves no undo step. Ignored while a load
    /// runs.
    void openSceneVolume(const QString& source, const QString& scene, const QString& series = {});

signals:
    /// The volume is in the document; fresh: opened alone (not a scene's own volume), so it
    /// sits in its patient placement with the automatic transfer function, selected, and wants
    /// framing.
    void volumeShown(bool fresh);

private:
    /// For a DICOM folder holding several series, asks which one; none when the user cancels.
    std::optional<SeriesPick> pickSeries(const QString& source);
    void start(const QString& source, const QString& scene, const SeriesPick& series = {});
    void tooLarge(const LoadedVolume& volume, glm::ivec3 factors);
    bool takeDownsampledCopy(const LoadedVolume& volume, glm::ivec3 factors);
    void loaded(const LoadedVolume& loaded);
    /// Asks, where the load should and the scene holds a volume, whether to replace it.
    bool replaceConfirmed(const LoadedVolume& loaded);
    void failed(const QString& message);
    void showProgress(const QString& label);
    void closeProgress();

    SceneDocument& m_document;
    const UserMessages& m_messages;
    GpuLimitsQuery m_gpuLimits;
    VolumeLoader* m_loader;
    QProgressDialog* m_progress = nullptr;
    bool m_startupLoad = false;   // the load running leaves no undo step
    bool m_askToReplace = false;  // the load running asks before it replaces a volume
    bool m_asking = false;        // that question is up
    // Of the load running: the limits its budget came from (the question about a volume too
    // large quotes them), and the scene it is for (empty for a volume opened alone).
    std::optional<render::GpuLimits> m_limits;
    QString m_scene;
    int m_images = 0;  // the DICOM series being read has this many image files
};

}  // namespace voxscope::ui
