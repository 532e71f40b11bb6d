#include "ui/loading/load_workflow.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QTimer>
#include <algorithm>

#include "core/base/input_error.h"
#include "core/io/isolated_reader.h"
#include "core/io/volume_source.h"
#include "ui/loading/series_chooser.h"
#include "ui/loading/volume_fit.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/user_messages.h"

namespace voxscope::ui {

LoadWorkflow::LoadWorkflow(SceneDocument& document, const UserMessages& messages,
                           GpuLimitsQuery gpuLimits, QObject* parent)
    : QObject(parent),
      m_document(document),
      m_messages(messages),
      m_gpuLimits(std::move(gpuLimits)),
      m_loader(new VolumeLoader(this)) {
    connect(m_loader, &VolumeLoader::tooLarge, this, &LoadWorkflow::tooLarge);
    connect(m_loader, &VolumeLoader::loaded, this, &LoadWorkflow::loaded);
    connect(m_loader, &VolumeLoader::failed, this, &LoadWorkflow::failed);
    connect(m_loader, &VolumeLoader::finished, this, [this] {
        m_startupLoad = false;
        m_askToReplace = false;
        m_scene.clear();
        closeProgress();
    });
}

bool LoadWorkflow::isRunning() const { return m_loader->isRunning() || m_asking; }

void LoadWorkflow::openVolume(const QString& source, bool askFirst) {
    if (isRunning()) {
        return;
    }
    // Asked once the file has been read: a file that is no volume gets its error alone, not a
    // question about replacing first.
    m_askToReplace = askFirst;
    const std::optional<SeriesPick> series = pickSeries(source);
    if (series) {
        start(source, QString(), *series);
    }
}

std::optional<SeriesPick> LoadWorkflow::pickSeries(const QString& source) {
    if (core::volumeSourceFormat(source.toStdString()) != "dicom") {
        return SeriesPick{};
    }
    std::vector<core::SeriesSummary> series;
    try {
        series = core::findDicomSeriesIsolated(source.toStdString());
    } catch (const core::InputError&) {
        return SeriesPick{};  // the load itself says what is wrong, as for any other file
    }
    const bool folder = QFileInfo(source).isDir();
    if (series.size() == 1 || !folder || m_messages.unattended()) {
        // A file names its own series; one series, or no one to ask: the one with most images.
        return SeriesPick{{}, series.front().images};
    }
    m_asking = true;  // no other load may start while the question is up
    SeriesChooser chooser(source, series, m_messages.parent());
    const bool chosen = chooser.exec() == QDialog::Accepted;
    m_asking = false;
    if (!chosen) {
        return std::nullopt;
    }
    return SeriesPick{QString::fromStdString(chooser.chosen().selector()), chooser.chosen().images};
}

void LoadWorkflow::openStartupVolume(const QString& source) {
    m_startupLoad = true;
    openVolume(source);
}

void LoadWorkflow::openSceneVolume(const QString& source, const QString& scene,
                                   const QString& series) {
    if (isRunning()) {
        return;
    }
    m_startupLoad = m_startupLoad || !m_document.isModified();
    start(source, scene, SeriesPick{series, 0});
}

void LoadWorkflow::start(const QString& source, const QString& scene, const SeriesPick& series) {
    m_scene = scene;
    m_images = series.images;
    // Asked before the load, so that the loader's thread knows at once whether the volume
    // fits: one that does not gets no histogram or gradients of its own (a copy replaces it).
    m_limits = m_gpuLimits();
    showProgress(tr("Loading %1...").arg(QFileInfo(source).fileName()));
    m_loader->start(source, m_limits ? std::optional(m_limits->volumeBudget()) : std::nullopt,
                    series.uid);
}

void LoadWorkflow::showProgress(const QString& label) {
    m_progress = new QProgressDialog(label, tr("Cancel"), 0, 1000, m_messages.parent());
    m_progress->setWindowModality(Qt::WindowModal);
    m_progress->setMinimumDuration(400);  // small files load before it would show
    connect(m_progress, &QProgressDialog::canceled, m_loader, &VolumeLoader::cancel);
    auto* poll = new QTimer(m_progress);
    connect(poll, &QTimer::timeout, this, [this] {
        if (m_progress) {
            m_progress->setValue(int(1000 * m_loader->progress()));
            if (m_images > 0 && !m_loader->isDownsampling()) {
                const int read = std::min(m_images, int(m_loader->readFraction() * m_images));
                m_progress->setLabelText(
                    tr("Reading DICOM images: %1 of %2").arg(read).arg(m_images));
            }
        }
    });
    poll->start(50);
}

void LoadWorkflow::closeProgress() {
    if (m_progress) {
        // Hidden now: the deletion waits for this event loop, and a question may come first.
        // reset() also stops the dialog's own timer, which setValue(0) starts and which would
        // show it again after 400 ms, window-modal over that question.
        m_progress->reset();
        m_progress->hide();
        m_progress->deleteLater();
        m_progress = nullptr;
    }
}

// A volume the GPU cannot hold is never cut silently: the user is told and offered a
// downsampled copy, which the loader makes on its thread, or keeps the current volume.
void LoadWorkflow::tooLarge(const LoadedVolume& volume, glm::ivec3 factors) {
    closeProgress();  // the read is over: it must not pop up over the question
    if (!takeDownsampledCopy(volume, factors)) {
        m_loader->decline();
        return;
    }
    showProgress(tr("Downsampling %1...").arg(QFileInfo(volume.source).fileName()));
    m_loader->downsample();
}

bool LoadWorkflow::takeDownsampledCopy(const LoadedVolume& volume, glm::ivec3 factors) {
    const render::GpuLimits& limits = *m_limits;  // a load without limits has no budget
    if (!copyFitsGpu(volume, limits, factors)) {
        m_messages.warn(tr("Volume too large"), noCopyFitsMessage(volume, limits));
        return false;
    }
    if (m_messages.unattended()) {
        m_messages.warn(tr("Volume too large for the GPU"),
                        downsampledWithoutAskingNote(volume, limits, factors));
        return true;
    }
    return askToLoadDownsampled(m_messages.parent(), volume, limits, factors);
}

void LoadWorkflow::failed(const QString& message) {
    closeProgress();  // before the message: it must not stay over it, nor pop up after 400 ms
    if (m_scene.isEmpty()) {
        m_messages.warn(
            m_loader->isDownsampling() ? tr("Cannot downsample") : tr("Cannot open volume"),
            message);
        return;
    }
    // One arg() call: a scene name holding "%2" must not be replaced by the message.
    m_messages.warn(tr("Cannot open the scene's volume"),
                    tr("%1: its volume did not load, so its volume node shows nothing (saving "
                       "the scene keeps the volume's path). %2")
                        .arg(QFileInfo(m_scene).fileName(), message));
}

bool LoadWorkflow::replaceConfirmed(const LoadedVolume& loaded) {
    if (!m_askToReplace || m_document.volumeNode() == core::kNoNode) {
        return true;
    }
    // The loader has finished its part: until the answer, no other load may start (its flags
    // would be this one's).
    m_asking = true;
    const auto answer = QMessageBox::question(
        m_messages.parent(), tr("Replace the volume?"),
        tr("The scene holds a volume already, and it shows one at a time. Replace it with %1?")
            .arg(QFileInfo(loaded.source).fileName()));
    m_asking = false;
    return answer == QMessageBox::Yes;
}

void LoadWorkflow::loaded(const LoadedVolume& loaded) {
    closeProgress();  // the read is over: it must not pop up over the question
    if (!replaceConfirmed(loaded)) {
        return;
    }
    const bool fresh = m_scene.isEmpty();  // not a scene's own volume
    m_document.setVolume(loaded, fresh ? SceneDocument::VolumeArrival::Fresh
                                       : SceneDocument::VolumeArrival::AsSaved);
    emit volumeShown(fresh);
    if (m_startupLoad) {
        m_startupLoad = false;
        m_document.undoStack().clear();
    }
}

}  // namespace voxscope::ui
