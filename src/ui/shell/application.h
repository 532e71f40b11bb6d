#pragma once

#include <string>

#include "core/io/transfer_look.h"

namespace voxscope::ui {

/// What the application is started with, as the command line parsed it (declared once, with
/// the commands' options, in app/).
struct StartOptions {
    std::string file;        // a volume to open; empty: the built-in phantom
    std::string scene;       // a scene file to open instead of a volume
    std::string screenshot;  // save a picture of the window once it has drawn, then quit
    /// --tf, --preset, --tf-range: an empty transferFunction keeps what the volume starts with
    /// (auto for a volume alone, its own for a scene), or auto over a range given alone.
    core::LookOptions look;
    std::string renderer = "auto";  // auto, gpu or cpu: how the views draw
};

/// Starts the desktop application. With a screenshot it saves a picture of the window once it
/// has drawn, then quits (exit 1 if the scene, its volume or the picture failed). Such a run
/// asks nothing: warnings are lines on stderr, and a volume too large for the GPU is shown as a
/// downsampled copy (one line on stderr says so; exit 1 where not even a copy fits). argv goes
/// to Qt. Returns the exit status.
int runApplication(int argc, char** argv, const StartOptions& options);

/// The OpenGL format and attributes every Voxscope window needs; call before QApplication.
void prepareOpenGl();

}  // namespace voxscope::ui
