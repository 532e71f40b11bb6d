#include "ui/transfer/preset_thumbnails.h"

#include <QMetaObject>
#include <chrono>

#include "core/cpu/fast/fast_ray_caster.h"
#include "core/scene/patient_placement.h"
#include "core/volume/value_domain.h"

namespace voxscope::ui {

namespace {

// A step of one voxel: half the samples of the views' 0.5, and at 96 pixels the coarser
// sampling does not show (opacity is corrected for the step, contracts section 2).
constexpr float kThumbnailStepVoxels = 1.0f;
// Closer than the CLI's 3.2, so that the volume fills most of the small picture.
constexpr float kThumbnailDistance = 2.4f;

core::RenderSettings thumbnailSettings(core::RenderSettings settings, const PresetLook& look) {
    settings = withLook(settings, look);
    settings.mode = core::RenderMode::DirectVolumeRendering;  // presets are DVR designs
    settings.stepVoxels = kThumbnailStepVoxels;
    settings.jitter = false;
    return settings;
}

QImage toQImage(const core::Image& image) {
    QImage out(image.width, image.height, QImage::Format_RGB32);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4& c = image.at(x, y);
            out.setPixel(x, y, qRgb(core::toByte(c.r), core::toByte(c.g), core::toByte(c.b)));
        }
    }
    return out;
}

}  // namespace

PresetThumbnails::PresetThumbnails(QObject* parent) : QObject(parent) {}

PresetThumbnails::~PresetThumbnails() { stop(); }

void PresetThumbnails::stop() {
    if (m_cancel) {
        m_cancel->store(true);
    }
    if (m_thread.joinable()) {
        m_thread.join();
    }
    m_running = false;
}

QImage PresetThumbnails::renderOne(const LoadedVolume& loaded, const PresetLook& look,
                                   const core::RenderSettings& settings) {
    const core::Volume& volume = *loaded.volume;
    const core::VolumeScene scene{volume,
                                  look.function,
                                  core::defaultValueDomain(volume),
                                  core::patientNodeTransform(volume).matrix(),
                                  loaded.bricks.get(),
                                  loaded.gradients.get()};
    core::OrbitCamera camera;
    camera.distance = kThumbnailDistance;
    // One thread: the views' own frames keep the other cores.
    return toQImage(
        core::renderFast(scene, camera, thumbnailSettings(settings, look), kSize, kSize, 1));
}

void PresetThumbnails::render(const LoadedVolume& volume, std::vector<PresetLook> looks,
                              core::RenderSettings settings) {
    stop();
    if (!volume.volume) {
        return;
    }
    const int generation = ++m_generation;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_running = true;
    // The thread holds its own references: the document may let go of the volume meanwhile.
    m_thread = std::thread(
        [this, volume, looks = std::move(looks), settings, generation, cancel = m_cancel] {
            const auto start = std::chrono::steady_clock::now();
            for (std::size_t i = 0; i < looks.size() && !cancel->load(); ++i) {
                const QImage image = renderOne(volume, looks[i], settings);
                // Queued to the GUI thread; the destructor joins this thread before `this` goes,
                // and Qt drops events posted to an object that is gone.
                QMetaObject::invokeMethod(this, [this, i, image, generation] {
                    if (generation == m_generation) {
                        emit thumbnailReady(int(i), image);
                    }
                });
            }
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            if (!cancel->load()) {
                QMetaObject::invokeMethod(this, [this, ms, generation] {
                    if (generation == m_generation) {
                        m_running = false;
                        m_lastMs = ms;
                        emit finished(ms);
                    }
                });
            }
        });
}

}  // namespace voxscope::ui
