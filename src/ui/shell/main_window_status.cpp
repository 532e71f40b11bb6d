// The main window's status bar, title and first layout: what it draws with, the volume it
// shows, the frame time, the probe's readout under the cursor; the docks on a small screen.
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>

#include "ui/document/volume_facts.h"
#include "ui/loading/volume_fit.h"
#include "ui/shell/main_window.h"
#include "ui/shell/opengl_support.h"

namespace voxscope::ui {

namespace {

// Short, so that the permanent labels beside it leave it whole at 1024 px; F1 lists the rest.
const QString kMouseHint = QObject::tr(
    "Left: select, drag (W move, E turn) | Right: orbit | Middle: pan | Wheel: zoom | "
    "F1: all keys");

}  // namespace

void MainWindow::buildStatusBar() {
    m_frameTime = new QLabel;
    m_frameTime->setMinimumWidth(m_frameTime->fontMetrics().horizontalAdvance("frame 0000.0 ms") +
                                 8);
    connect(m_views, &ViewGrid::frameTimed, this,
            [this](double ms) { m_frameTime->setText(tr("frame %1 ms").arg(ms, 0, 'f', 1)); });
    // Which renderer draws the views, always: a user comparing timings needs to know.
    if (!m_drawing.cpuReason.isEmpty()) {
        // Short, so that the mouse hint keeps its room at 1024 and 1280 pixels; why, in the
        // tooltip.
        auto* note = new QLabel(tr("CPU views"));
        note->setToolTip(tr("Views drawn on the CPU (%1)").arg(m_drawing.cpuReason));
        note->setObjectName("cpuViewsLabel");
        note->setStyleSheet("color: #b35c00;");
        statusBar()->addPermanentWidget(note);
    } else {
        // The driver's name without its details: the whole string is in the tooltip.
        const QString& renderer = m_drawing.glRenderer;
        const QString name = shortRendererName(renderer);
        auto* note = new QLabel(isSoftwareRenderer(renderer) ? tr("OpenGL: %1 (software)").arg(name)
                                                             : tr("OpenGL: %1").arg(name));
        note->setToolTip(renderer);
        note->setObjectName("openGlLabel");
        statusBar()->addPermanentWidget(note);
    }
    m_volumeInfo = new QLabel;
    m_volumeInfo->setObjectName("volumeInfoLabel");
    statusBar()->addPermanentWidget(m_volumeInfo);
    statusBar()->addPermanentWidget(m_frameTime);
    // Says, for as long as it shows, that the volume is a downsampled copy (volume_fit.h).
    m_downsampled = new QLabel;
    m_downsampled->setObjectName("downsampledLabel");
    m_downsampled->setStyleSheet("color: #b35c00; font-weight: bold;");
    m_downsampled->hide();
    statusBar()->addPermanentWidget(m_downsampled);
    statusBar()->showMessage(kMouseHint);
    // Under the cursor in a slice view: the voxel's value, index and position.
    for (int i = 0; i < ViewGrid::kViewCount; ++i) {
        connect(m_views->viewport(i), &ViewportWidget::sliceProbed, this,
                [this](const QString& text) {
                    statusBar()->showMessage(text.isEmpty() ? kMouseHint : text);
                });
    }
}

void MainWindow::updateTitle() {
    const QString name = m_document->filePath().isEmpty()
                             ? tr("untitled")
                             : QFileInfo(m_document->filePath()).fileName();
    const bool volumeNode = m_document->volumeNode() != core::kNoNode;
    const QString note = volumeNode ? downsampleNote(m_document->loadedVolume()) : QString();
    // What the file held beyond the volume shown (the later volumes of a 4D file) goes in the
    // title too: the picture alone cannot say it.
    QStringList notes = volumeNode ? m_document->loadedVolume().notes : QStringList();
    if (!note.isEmpty()) {
        notes.prepend(note);
    }
    setWindowTitle(notes.isEmpty()
                       ? QString("%1[*] - Voxscope").arg(name)
                       : QString("%1 (%2)[*] - Voxscope").arg(name, notes.join(tr("; "))));
    setWindowModified(m_document->isModified());
    const std::shared_ptr<const core::Volume>& volume = m_document->loadedVolume().volume;
    const bool shown = volume && m_document->volumeNode() != core::kNoNode;
    // The size and the values, short beside the probe's readout; the whole summary on hover.
    const VolumeFacts facts = shown ? volumeFacts(*volume) : VolumeFacts{};
    m_volumeInfo->setText(shown ? tr("%1, values %2").arg(facts.voxels, facts.values) : QString());
    m_volumeInfo->setToolTip(shown ? volumeSummary(*volume) : QString());
    m_downsampled->setText(note.isEmpty() ? QString() : tr("Volume %1").arg(note));
    m_downsampled->setVisible(!note.isEmpty());
}

void MainWindow::fitTo(QSize available) {
    const QSize roomy(1280, 860);
    resize(available.boundedTo(roomy));
    if (available.width() >= roomy.width() && available.height() >= roomy.height()) {
        return;
    }
    // Two dock columns leave four views of about 210 pixels on a 1024-pixel screen: the docks
    // share one column as tabs (as Slicer's module panel does), the transfer function raised.
    QDockWidget* transfer = m_docks[2];  // m_docks: Scene, Properties, Transfer function, ...
    for (QDockWidget* dock : m_docks) {
        if (dock != transfer) {
            tabifyDockWidget(transfer, dock);
        }
    }
    transfer->raise();
}

}  // namespace voxscope::ui
