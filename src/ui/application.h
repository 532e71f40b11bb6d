#pragma once

namespace voxscope::ui {

/// Starts the desktop application: `voxscope [--scene FILE.json] [--screenshot OUT.png]`.
/// With --screenshot it saves a picture of the window once it has drawn, then quits (exit 1 if
/// the scene or the picture failed). Returns the exit status.
int runApplication(int argc, char** argv);

/// The OpenGL format and attributes every Voxscope window needs; call before QApplication.
void prepareOpenGl();

}  // namespace voxscope::ui
