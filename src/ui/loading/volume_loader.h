#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "core/volume/downsample.h"
#include "ui/document/scene_document.h"

namespace voxscope::ui {

/// Loads a volume on a worker thread, so the window keeps repainting: reads it, then computes
/// its histogram and gradients. Given the GPU's budget, a volume that does not fit gets neither
/// (a downsampled copy would replace it): tooLarge asks the GUI thread, which answers with
/// downsample(), a second phase on a worker thread that makes the copy with its histogram and
/// gradients, or with decline(). Every outcome arrives as a signal on the GUI thread. One load
/// at a time.
class VolumeLoader : public QObject {
    Q_OBJECT

public:
    explicit VolumeLoader(QObject* parent = nullptr);
    ~VolumeLoader() override;  // cancels a running load and waits for it

    /// source: a raw file's path or phantom:NAME[:N]. budget: what the GPU holds of one volume
    /// (render::GpuLimits::volumeBudget()); nullopt, where no GL context could tell, takes any.
    /// seriesUid: the DICOM series to read (empty: the one with the most images).
    void start(const QString& source, std::optional<core::TextureBudget> budget = std::nullopt,
               const QString& seriesUid = {});
    /// The answers to tooLarge. downsample: makes the copy with the factors tooLarge gave, then
    /// loaded(copy) (factors and sourceDims set), or failed or cancelled.
    void downsample();
    /// decline: drops the volume read; cancelled(), as when the user cancels the load.
    void decline();
    void cancel() { m_cancel = true; }
    /// From start() to finished(), the wait for an answer to tooLarge included.
    bool isRunning() const { return m_running; }
    /// The phase running (or the last one) makes the downsampled copy, not the first read.
    bool isDownsampling() const { return m_downsampling; }
    /// Of the phase running, 0 to 1.
    double progress() const { return m_progress; }
    /// Of the reading phase alone, the fraction read (a DICOM series: images read / images).
    double readFraction() const { return m_readFraction; }

signals:
    /// The volume read does not fit the budget. factors: the smallest with which a copy fits,
    /// as far as any can (core::downsampleFactorsToFit). No histogram or gradients are made for
    /// it. The load waits for downsample() or decline(); a receiver must call one of them.
    void tooLarge(const voxscope::ui::LoadedVolume& volume, glm::ivec3 factors);
    void loaded(const voxscope::ui::LoadedVolume& volume);
    void failed(const QString& message);
    void cancelled();
    /// After any of the three above, once per start(): at the end of the whole load, the
    /// question and the downsampled copy included.
    void finished();

private:
    void read(const QString& source, const QString& seriesUid,
              std::optional<core::TextureBudget> budget);
    void makeCopy(LoadedVolume volume, glm::ivec3 factors);
    /// Runs `phase` on the worker thread; an exception it throws ends the load as failed (with
    /// outOfMemory for std::bad_alloc) or cancelled.
    void runOnWorker(const QString& outOfMemory, std::function<void()> phase);
    /// Posts to the GUI thread: `emitOutcome`, then finished().
    void finish(std::function<void()> emitOutcome);

    std::thread m_worker;
    std::atomic<double> m_progress{0.0};
    std::atomic<double> m_readFraction{0.0};
    std::atomic<bool> m_cancel{false};
    std::atomic<bool> m_running{false};
    bool m_downsampling = false;  // GUI thread only
    // GUI thread only: the volume tooLarge reported, until downsample() or decline().
    LoadedVolume m_tooLarge;
    glm::ivec3 m_factors{1};
};

}  // namespace voxscope::ui
