#pragma once

#include <QString>
#include <optional>

#include "render/gpu_limits.h"
#include "ui/document/scene_document.h"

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

/// True when the copy downsampled by these factors (VolumeLoader::tooLarge's) fits the GPU;
/// false when not even that does (a budget under one voxel).
bool copyFitsGpu(const LoadedVolume& loaded, const render::GpuLimits& limits, glm::ivec3 factors);
/// The warning for a volume of which not even a downsampled copy fits.
QString noCopyFitsMessage(const LoadedVolume& loaded, const render::GpuLimits& limits);

/// For a volume the GPU cannot hold, of which a copy downsampled by these factors fits: a modal
/// dialog ("downsampleDialog", tooLargeMessage) offers the copy (button "loadDownsampledButton")
/// or Cancel. True when the user takes the copy. Nothing is cut silently.
bool askToLoadDownsampled(QWidget* parent, const LoadedVolume& loaded,
                          const render::GpuLimits& limits, glm::ivec3 factors);
/// Where nobody is there to ask (voxscope --screenshot), the copy is taken and this one line
/// says so: "big.raw: too large for this GPU: it has more than 32 voxels a side
/// (GL_MAX_3D_TEXTURE_SIZE); shown as a copy downsampled 2x (64x64x64 -> 32x32x32), marked so
/// in the title and the status bar".
QString downsampledWithoutAskingNote(const LoadedVolume& loaded, const render::GpuLimits& limits,
                                     glm::ivec3 factors);

/// "downsampled 2x: 512x512x134 -> 256x256x67" for a downsampled copy, empty otherwise.
QString downsampleNote(const LoadedVolume& loaded);

}  // namespace voxscope::ui
