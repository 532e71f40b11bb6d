#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <thread>

#include "ui/scene_document.h"

namespace voxscope::ui {

/// Loads a volume and computes its histogram on a worker thread, so the window keeps
/// repainting; the outcome arrives as a signal on the GUI thread. One load at a time.
class VolumeLoader : public QObject {
    Q_OBJECT

public:
    explicit VolumeLoader(QObject* parent = nullptr);
    ~VolumeLoader() override;  // cancels a running load and waits for it

    /// source: a raw file's path or phantom:NAME[:N].
    void start(const QString& source);
    void cancel() { m_cancel = true; }
    bool isRunning() const { return m_running; }
    /// 0 to 1.
    double progress() const { return m_progress; }

signals:
    void loaded(const voxscope::ui::LoadedVolume& volume);
    void failed(const QString& message);
    void cancelled();
    /// After any of the three above.
    void finished();

private:
    void run(QString source);

    std::thread m_worker;
    std::atomic<double> m_progress{0.0};
    std::atomic<bool> m_cancel{false};
    std::atomic<bool> m_running{false};
};

}  // namespace voxscope::ui
