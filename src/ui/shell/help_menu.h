#pragma once

#include <QString>

class QMainWindow;
class QMenuBar;

namespace voxscope::ui {

/// The keyboard and mouse page, as HTML: every shortcut of the window's menus and toolbars,
/// read from their actions (the page lists what is registered, so the two cannot differ), then
/// the keys and mouse gestures over the views.
QString keyboardAndMousePage(const QMainWindow& window);

/// What Help > About says: the program, and the versions of Qt, the OpenGL driver
/// (`glRenderer`, GL_RENDERER; empty where the views draw on the CPU), ITK and GDCM.
QString aboutText(const QString& glRenderer);

/// Help > Keyboard and mouse (F1) and Help > About, last in the window's menu bar.
void addHelpMenu(QMainWindow& window, const QString& glRenderer);

}  // namespace voxscope::ui
