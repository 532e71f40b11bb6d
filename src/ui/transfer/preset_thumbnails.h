#pragma once

#include <QImage>
#include <QObject>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "core/scene/render_settings.h"
#include "ui/document/scene_document.h"
#include "ui/transfer/transfer_presets.h"

namespace voxscope::ui {

/// Renders the preset gallery's thumbnails of one volume with the fast CPU renderer on a thread
/// of its own, one after the other, so that the window never waits for them. Each arrives by
/// thumbnailReady; a new render() or the destructor stops the last one (after the thumbnail in
/// hand: well under a second) and its results never arrive.
class PresetThumbnails : public QObject {
    Q_OBJECT

public:
    /// Thumbnails are this many pixels a side.
    static constexpr int kSize = 96;

    explicit PresetThumbnails(QObject* parent = nullptr);
    ~PresetThumbnails() override;

    /// One thumbnail per look, of `volume` seen from the front left and above (the CLI's default
    /// camera, a little closer) in patient orientation, with `settings` in DVR (the look's own
    /// lighting where it has one), at a step of one voxel.
    void render(const LoadedVolume& volume, std::vector<PresetLook> looks,
                core::RenderSettings settings);
    bool isRunning() const { return m_running; }
    /// Milliseconds the last finished render() took for all its thumbnails.
    double lastMilliseconds() const { return m_lastMs; }

    /// One thumbnail, as the gallery draws it (a thread of its own is not needed for it).
    static QImage renderOne(const LoadedVolume& volume, const PresetLook& look,
                            const core::RenderSettings& settings);

signals:
    void thumbnailReady(int index, const QImage& image);
    void finished(double milliseconds);

private:
    void stop();

    std::thread m_thread;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    int m_generation = 0;  // of the render running; results of older ones are dropped
    bool m_running = false;
    double m_lastMs = 0.0;
};

}  // namespace voxscope::ui
