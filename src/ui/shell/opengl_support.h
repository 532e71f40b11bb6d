#pragma once

#include <QString>

namespace voxscope::ui {

/// Whether the views can draw with OpenGL 3.3, and if not, why.
struct OpenGlSupport {
    bool usable = false;
    QString reason;    // empty when usable
    QString renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"; empty without
    /// The driver rasterises on the CPU (Mesa's llvmpipe, softpipe or swrast): the status bar
    /// says so, since frame times there are a CPU's.
    bool software = false;
};

/// GL_RENDERER names a rasteriser that runs on the CPU.
bool isSoftwareRenderer(const QString& renderer);

/// The driver's name without its details: "llvmpipe" for "llvmpipe (LLVM 15.0.6, 256 bits)",
/// "NVIDIA H100 80GB HBM3" for "NVIDIA H100 80GB HBM3/PCIe/SSE2".
QString shortRendererName(const QString& renderer);

/// Makes a context of the default format (ui::prepareOpenGl asks for 3.3 core) on an offscreen
/// surface and reads its version. Where none can be made, or it is older than 3.3, the views
/// draw on the CPU instead: a window holding a QOpenGLWidget on a platform without OpenGL
/// crashes inside Qt's backing store, so the check comes before any view is made. Needs a
/// QGuiApplication.
OpenGlSupport probeOpenGl();

}  // namespace voxscope::ui
