#pragma once

#include <QString>
#include <optional>

#include "render/gpu_limits.h"
#include "ui/scene_document.h"

class QOpenGLWidget;
class QWidget;

namespace voxscope::ui {

/// The GPU's limits, asked through the viewport's context when it has drawn, else through a
/// short-lived context that shares with the application's (Qt::AA_ShareOpenGLContexts).
/// nullopt when no context can be made at all.
std::optional<render::GpuLimits> queryGpuLimits(QOpenGLWidget* viewport);

/// What the dialog tells the user about a volume the GPU cannot hold: its dims and size, the
/// limit it breaks (and the free memory, or that the driver cannot tell), and the copy offered.
QString tooLargeMessage(const LoadedVolume& loaded, const render::GpuLimits& limits,
                        glm::ivec3 factors);

/// The volume to show for a loaded one: the volume itself when it fits the GPU; when it does
/// not, a modal dialog ("downsampleDialog") says so and offers a downsampled copy (button
/// "loadDownsampledButton") or Cancel. Returns the copy (marked in LoadedVolume::factors) if the
/// user takes it, nullopt on Cancel or when not even one voxel would fit. Nothing is cut
/// silently.
std::optional<LoadedVolume> fitVolumeToGpu(QWidget* parent, const LoadedVolume& loaded,
                                           const render::GpuLimits& limits);

/// "downsampled 2x: 512x512x134 -> 256x256x67" for a downsampled copy, empty otherwise.
QString downsampleNote(const LoadedVolume& loaded);

}  // namespace voxscope::ui
