#include "ui/loading/volume_fit.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QPushButton>

#include "core/volume/downsample.h"

namespace voxscope::ui {

namespace {

// "67.0 MiB", "25.0 KiB", "1.50 GiB".
QString sizeText(std::uint64_t bytes) {
    const double kib = double(bytes) / 1024.0;
    if (kib < 1024.0) {
        return QObject::tr("%1 KiB").arg(kib, 0, 'f', 1);
    }
    if (kib < 1024.0 * 1024.0) {
        return QObject::tr("%1 MiB").arg(kib / 1024.0, 0, 'f', 1);
    }
    return QObject::tr("%1 GiB").arg(kib / (1024.0 * 1024.0), 0, 'f', 2);
}

QString dimsText(glm::ivec3 dims) { return QString::fromStdString(core::formatDims(dims)); }

std::uint64_t byteCountOf(glm::ivec3 dims, core::VoxelType type) {
    return std::uint64_t(dims.x) * std::uint64_t(dims.y) * std::uint64_t(dims.z) *
           std::uint64_t(core::bytesPerVoxel(type));
}

QString memoryText(const render::GpuLimits& limits) {
    if (!limits.freeMemoryBytes) {
        return QObject::tr("Free GPU memory: unknown (the driver cannot tell).");
    }
    return QObject::tr("Free GPU memory: %1 (%2); a volume may take %3 of it.")
        .arg(sizeText(*limits.freeMemoryBytes), QString::fromStdString(limits.memorySource))
        .arg(QString::number(int(render::kVolumeMemoryShare * 100)) + "%");
}

// The limits the volume breaks: "it has more than 32 voxels a side (GL_MAX_3D_TEXTURE_SIZE)",
// and/or that it needs more than the memory a volume may take.
QString brokenLimitsText(const core::Volume& volume, const core::TextureBudget& budget) {
    const glm::ivec3 dims = volume.dims();
    QStringList broken;
    if (dims.x > budget.maxSide || dims.y > budget.maxSide || dims.z > budget.maxSide) {
        broken << QObject::tr("it has more than %1 voxels a side (GL_MAX_3D_TEXTURE_SIZE)")
                      .arg(budget.maxSide);
    }
    if (budget.maxBytes && volume.byteCount() > *budget.maxBytes) {
        broken << QObject::tr("it needs more than the %1 of GPU memory a volume may take")
                      .arg(sizeText(*budget.maxBytes));
    }
    return broken.join(QObject::tr(", and "));
}

}  // namespace

std::optional<render::GpuLimits> queryGpuLimits(QOpenGLWidget* viewport) {
    if (viewport && viewport->context() && viewport->context()->isValid()) {
        viewport->makeCurrent();
        const render::GpuLimits limits = render::queryGpuLimits();
        viewport->doneCurrent();
        return limits;
    }
    // No viewport has drawn yet (the window is not shown): a context of the same share group.
    QOffscreenSurface surface;
    surface.setFormat(QSurfaceFormat::defaultFormat());
    surface.create();
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    context.setShareContext(QOpenGLContext::globalShareContext());
    if (!context.create() || !context.makeCurrent(&surface)) {
        return std::nullopt;
    }
    const render::GpuLimits limits = render::queryGpuLimits();
    context.doneCurrent();
    return limits;
}

QString tooLargeMessage(const LoadedVolume& loaded, const render::GpuLimits& limits,
                        glm::ivec3 factors) {
    const core::Volume& volume = *loaded.volume;
    const glm::ivec3 dims = volume.dims();
    const glm::ivec3 copyDims = core::downsampledDims(dims, factors);
    // One arg() call: a file name holding "%3" must not be replaced by the next one.
    return QObject::tr(
               "%1 is %2 voxels of %3 bits (%4), more than this GPU can hold: %5.\n%6\n\n"
               "Showing it as it is would cut it. A copy downsampled %7 (each voxel the mean of "
               "a block) has %8 voxels (%9) and the same physical size. The file stays as it is.")
        .arg(QFileInfo(loaded.source).fileName(), dimsText(dims),
             QString::number(core::bitsPerVoxel(volume.type())), sizeText(volume.byteCount()),
             brokenLimitsText(volume, limits.volumeBudget()), memoryText(limits),
             QString::fromStdString(core::formatFactors(factors)), dimsText(copyDims),
             sizeText(byteCountOf(copyDims, volume.type())));
}

bool copyFitsGpu(const LoadedVolume& loaded, const render::GpuLimits& limits, glm::ivec3 factors) {
    const core::Volume& volume = *loaded.volume;
    return core::fitsBudget(core::downsampledDims(volume.dims(), factors), volume.type(),
                            limits.volumeBudget());
}

QString noCopyFitsMessage(const LoadedVolume& loaded, const render::GpuLimits& limits) {
    return QObject::tr(
               "%1: expected a volume this GPU can hold, found %2 voxels; not even a "
               "downsampled copy fits. %3")
        .arg(loaded.source, dimsText(loaded.volume->dims()), memoryText(limits));
}

bool askToLoadDownsampled(QWidget* parent, const LoadedVolume& loaded,
                          const render::GpuLimits& limits, glm::ivec3 factors) {
    QMessageBox box(QMessageBox::Warning, QObject::tr("Volume too large for the GPU"),
                    tooLargeMessage(loaded, limits, factors), QMessageBox::NoButton, parent);
    box.setObjectName("downsampleDialog");
    QPushButton* accept =
        box.addButton(QObject::tr("Load a downsampled copy"), QMessageBox::AcceptRole);
    accept->setObjectName("loadDownsampledButton");
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(accept);
    box.exec();
    return box.clickedButton() == accept;
}

QString downsampledWithoutAskingNote(const LoadedVolume& loaded, const render::GpuLimits& limits,
                                     glm::ivec3 factors) {
    const glm::ivec3 dims = loaded.volume->dims();
    // One arg() call: a file name holding "%2" must not be replaced by the next one.
    return QObject::tr(
               "%1: too large for this GPU: %2; shown as a copy downsampled %3 (%4 -> "
               "%5), marked so in the title and the status bar")
        .arg(loaded.source, brokenLimitsText(*loaded.volume, limits.volumeBudget()),
             QString::fromStdString(core::formatFactors(factors)), dimsText(dims),
             dimsText(core::downsampledDims(dims, factors)));
}

QString downsampleNote(const LoadedVolume& loaded) {
    if (!loaded.volume || !loaded.isDownsampled()) {
        return {};
    }
    return QObject::tr("downsampled %1: %2 -> %3")
        .arg(QString::fromStdString(core::formatFactors(loaded.factors)),
             dimsText(loaded.sourceDims), dimsText(loaded.volume->dims()));
}

}  // namespace voxscope::ui
