#include "ui/loading/volume_loader.h"

#include <QMetaObject>
#include <new>
#include <utility>

#include "core/io/volume_source.h"

namespace voxscope::ui {

namespace {

// Of the progress bar, reading takes this share and the histogram and gradients the rest.
constexpr double kReadShare = 0.85;
// Of the downsampling phase's bar, the box filter takes this share and the copy's histogram and
// gradients the rest (the pancreas, 512x512x134 at 2x2x1, on a 2-core Xeon: 0.1 to 0.2 s each).
constexpr double kDownsampleShare = 0.5;

// What is computed once from a volume shown: its histogram, its bricks for the CPU views'
// empty-space skipping and, if not too many voxels, its precomputed gradients (so that the
// first shaded frame does not wait for them).
LoadedVolume withDerivedData(core::Volume volume, const QString& source) {
    LoadedVolume loaded;
    loaded.histogram = core::computeHistogram(volume, core::defaultValueDomain(volume));
    if (volume.voxelCount() <= core::GradientVolume::kMaxVoxels) {
        loaded.gradients = std::make_shared<const core::GradientVolume>(volume);
    }
    loaded.bricks = std::make_shared<const core::BrickGrid>(volume);
    loaded.volume = std::make_shared<const core::Volume>(std::move(volume));
    loaded.source = source;
    return loaded;
}

}  // namespace

VolumeLoader::VolumeLoader(QObject* parent) : QObject(parent) {}

VolumeLoader::~VolumeLoader() {
    m_cancel = true;
    if (m_worker.joinable()) {
        m_worker.join();
    }
}

void VolumeLoader::start(const QString& source, std::optional<core::TextureBudget> budget,
                         const QString& seriesUid) {
    m_running = true;
    m_downsampling = false;
    runOnWorker(tr("%1: not enough memory to load it").arg(source),
                [this, source, seriesUid, budget] { read(source, seriesUid, budget); });
}

void VolumeLoader::downsample() {
    m_downsampling = true;
    // The worker takes the only reference: the full-size volume goes once the copy is made.
    runOnWorker(tr("%1: not enough memory for the downsampled copy").arg(m_tooLarge.source),
                [this, volume = std::exchange(m_tooLarge, {}), factors = m_factors]() mutable {
                    makeCopy(std::move(volume), factors);
                });
}

void VolumeLoader::decline() {
    m_tooLarge = {};
    finish([this] { emit cancelled(); });
}

void VolumeLoader::runOnWorker(const QString& outOfMemory, std::function<void()> phase) {
    if (m_worker.joinable()) {
        m_worker.join();  // the previous phase has reported already: it only has to end
    }
    m_cancel = false;
    m_progress = 0.0;
    m_readFraction = 0.0;
    m_worker = std::thread([this, outOfMemory, phase = std::move(phase)] {
        try {
            phase();
        } catch (const core::LoadCancelled&) {
            finish([this] { emit cancelled(); });
        } catch (const core::InputError& e) {
            finish([this, message = QString::fromStdString(e.what())] { emit failed(message); });
        } catch (const std::bad_alloc&) {
            finish([this, outOfMemory] { emit failed(outOfMemory); });
        }
    });
}

void VolumeLoader::finish(std::function<void()> emitOutcome) {
    // Queued even from the GUI thread, so an outcome never arrives inside the call that caused
    // it; a loader destroyed meanwhile drops it. The callers move the volume into emitOutcome,
    // so once it is posted the worker holds none of it (a volume closed at once is freed).
    QMetaObject::invokeMethod(
        this,
        [this, emitOutcome = std::move(emitOutcome)] {
            m_running = false;
            emitOutcome();
            emit finished();
        },
        Qt::QueuedConnection);
}

void VolumeLoader::read(const QString& source, const QString& seriesUid,
                        std::optional<core::TextureBudget> budget) {
    // Raw files and DICOM series report as they are read (a series after each file); NRRD,
    // MetaImage and NIfTI are read in one library call, so their bar moves at the end only.
    core::OpenedVolume opened = core::openVolumeWithFacts(
        source.toStdString(), seriesUid.toStdString(), [this](double fraction) {
            m_readFraction = fraction;
            m_progress = kReadShare * fraction;
            return !m_cancel.load();
        });
    core::Volume volume = std::move(opened.volume);
    QStringList notes;
    for (const std::string& note : opened.facts.notes) {
        notes << QString::fromStdString(note);
    }
    if (!budget || core::fitsBudget(volume.dims(), volume.type(), *budget)) {
        LoadedVolume loaded = withDerivedData(std::move(volume), source);
        loaded.series = seriesUid;
        loaded.notes = notes;
        m_progress = 1.0;
        finish([this, loaded = std::move(loaded)] { emit this->loaded(loaded); });
        return;
    }
    if (m_cancel) {
        throw core::LoadCancelled();  // a Cancel pressed as the read ended: no question after it
    }
    const glm::ivec3 factors = core::downsampleFactorsToFit(volume.dims(), volume.type(), *budget);
    LoadedVolume tooLarge;
    tooLarge.volume = std::make_shared<const core::Volume>(std::move(volume));
    tooLarge.source = source;
    tooLarge.series = seriesUid;
    tooLarge.notes = notes;
    m_progress = 1.0;
    QMetaObject::invokeMethod(
        this,
        [this, tooLarge = std::move(tooLarge), factors] {
            m_tooLarge = tooLarge;
            m_factors = factors;
            emit this->tooLarge(tooLarge, factors);
        },
        Qt::QueuedConnection);
}

void VolumeLoader::makeCopy(LoadedVolume volume, glm::ivec3 factors) {
    core::Volume copy = core::downsample(*volume.volume, factors, [this](double fraction) {
        m_progress = kDownsampleShare * fraction;
        return !m_cancel.load();
    });
    const glm::ivec3 sourceDims = volume.volume->dims();
    // Let go of the full-size volume before the gradients (4 bytes a voxel of the copy), so the
    // peak is the larger of the two steps, not their sum.
    volume.volume.reset();
    LoadedVolume loaded = withDerivedData(std::move(copy), volume.source);
    loaded.series = volume.series;
    loaded.notes = volume.notes;
    loaded.factors = factors;
    loaded.sourceDims = sourceDims;
    m_progress = 1.0;
    finish([this, loaded = std::move(loaded)] { emit this->loaded(loaded); });
}

}  // namespace voxscope::ui
