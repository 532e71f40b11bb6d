#pragma once

namespace voxscope::ui {

/// Starts the desktop application: `voxscope [--scene FILE.json] [--screenshot OUT.png]`.
/// With --screenshot it saves a picture of the window once it has drawn, then quits (exit 1 if
/// the scene, its volume or the picture failed). Such a run asks nothing: warnings are lines
/// on stderr, and a volume too large for the GPU is shown as a downsampled copy (one line on
/// stderr says so; exit 1 where not even a copy fits). Returns the exit status.
int runApplication(int argc, char** argv);

/// The OpenGL format and attributes every Voxscope window needs; call before QApplication.
void prepareOpenGl();

}  // namespace voxscope::ui
