#include "ui/volume_loader.h"

#include <QMetaObject>
#include <new>

#include "core/raw_loader.h"
#include "core/volume_source.h"

namespace voxscope::ui {

namespace {

// Of the progress bar, reading takes this share and the histogram the rest.
constexpr double kReadShare = 0.85;

}  // namespace

VolumeLoader::VolumeLoader(QObject* parent) : QObject(parent) {}

VolumeLoader::~VolumeLoader() {
    m_cancel = true;
    if (m_worker.joinable()) {
        m_worker.join();
    }
}

void VolumeLoader::start(const QString& source) {
    if (m_worker.joinable()) {
        m_worker.join();  // the previous load has reported already: it only has to end
    }
    m_cancel = false;
    m_progress = 0.0;
    m_running = true;
    m_worker = std::thread([this, source] { run(source); });
}

void VolumeLoader::run(QString source) {
    // Each outcome is delivered on the GUI thread; a loader destroyed meanwhile drops it.
    const auto deliver = [this](auto emitOutcome) {
        QMetaObject::invokeMethod(
            this,
            [this, emitOutcome] {
                m_running = false;
                emitOutcome();
                emit finished();
            },
            Qt::QueuedConnection);
    };
    try {
        const std::string text = source.toStdString();
        core::Volume volume = text.starts_with("phantom:")
                                  ? core::openVolume(text)
                                  : core::loadRaw(text, [this](double fraction) {
                                        m_progress = kReadShare * fraction;
                                        return !m_cancel.load();
                                    });
        LoadedVolume loaded;
        loaded.histogram = core::computeHistogram(volume, core::defaultValueDomain(volume));
        if (volume.voxelCount() <= core::GradientVolume::kMaxVoxels) {
            loaded.gradients = std::make_shared<const core::GradientVolume>(volume);
        }
        loaded.volume = std::make_shared<const core::Volume>(std::move(volume));
        loaded.source = source;
        m_progress = 1.0;
        deliver([this, loaded] { emit this->loaded(loaded); });
    } catch (const core::LoadCancelled&) {
        deliver([this] { emit cancelled(); });
    } catch (const core::InputError& e) {
        deliver([this, message = QString::fromStdString(e.what())] { emit failed(message); });
    } catch (const std::bad_alloc&) {
        deliver(
            [this, source] { emit failed(tr("%1: not enough memory to load it").arg(source)); });
    }
}

}  // namespace voxscope::ui
