#include "ui/shell/help_menu.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtGlobal>
#include <set>

#include "ui/views/interaction/look_from.h"
#include "ui/views/interaction/slice_commands.h"
#include "ui/views/interaction/slice_keys.h"

namespace voxscope::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("HelpMenu", text); }

// What a row calls an action: its menu text without the mnemonic's "&" and without a key
// written after it ("Move (W)"); the undo and redo actions, whose text names the next step,
// carry a fixed name.
QString nameOf(const QAction& action) {
    const QVariant fixed = action.property("helpName");
    QString name = fixed.isValid() ? fixed.toString() : action.text();
    name.remove('&');
    // " (W)": a single key; "Anterior (front)" keeps its words.
    const qsizetype bracket = name.lastIndexOf(" (");
    if (bracket > 0 && name.endsWith(')') && name.size() - bracket == 4) {
        name.truncate(bracket);
    }
    return name.toHtmlEscaped();
}

QString keysOf(const QAction& action) {
    QStringList keys;
    for (const QKeySequence& key : action.shortcuts()) {
        keys << "<b>" + key.toString(QKeySequence::NativeText).toHtmlEscaped() + "</b>";
    }
    return keys.join(tr(" or "));
}

// keys: HTML, each key or gesture in bold.
QString row(const QString& keys, const QString& what) {
    return QString("<tr><td>%1</td><td>%2</td></tr>").arg(keys, what);
}

QString bold(const QString& text) { return "<b>" + text + "</b>"; }

// Depth first through a menu: "Menu > Submenu > Entry" for each action with a key.
void menuRows(const QMenu& menu, const QString& path, std::set<const QAction*>& seen,
              QString& rows) {
    for (const QAction* action : menu.actions()) {
        if (action->menu()) {
            menuRows(*action->menu(), path + " &gt; " + nameOf(*action), seen, rows);
        } else if (!action->shortcuts().isEmpty() && seen.insert(action).second) {
            rows += row(keysOf(*action), path + " &gt; " + nameOf(*action));
        }
    }
}

QString key(Qt::Key key, bool ctrl = false) {
    const QKeySequence sequence = ctrl ? QKeySequence(Qt::CTRL | key) : QKeySequence(key);
    return sequence.toString(QKeySequence::NativeText).toHtmlEscaped();
}

// Over the views: read from the interaction objects' own tables where they keep one.
QString viewRows() {
    QString rows;
    rows +=
        row(bold(tr("Left click")), tr("Select what the picture shows there; in a slice: move the "
                                       "crosshair there"));
    rows +=
        row(bold(tr("Left drag")), tr("With Move or Turn: move or turn the node under the press; "
                                      "with Crop: drag a crop face or the clip plane; in a slice: "
                                      "window (across) and level (up and down)"));
    rows += row(bold(tr("Right drag")), tr("Orbit the 3D view; pan a 2D view"));
    rows += row(bold(tr("Middle drag, Shift + right drag")), tr("Pan"));
    rows += row(bold(tr("Wheel")), tr("Zoom; in a slice: step through the slices"));
    rows += row(bold(tr("Ctrl + click")), tr("Add a transfer-function peak at the value under the "
                                             "pointer (3D view and slices)"));
    rows +=
        row(bold(tr("Shift + click (3D view)")), tr("Move the crosshair to where the ray meets the "
                                                    "volume"));
    rows += row(bold(tr("Shift + left drag (slice)")), tr("Move the crosshair with the pointer"));
    rows += row(bold(tr("Ctrl + left drag (slice)")),
                tr("Measure a distance in mm (%1 clears it)").arg(key(Qt::Key_Escape)));
    rows += row(QString("%1, %2, %3, %4")
                    .arg(bold(key(Qt::Key_PageUp)), bold(key(Qt::Key_PageDown)),
                         bold(key(Qt::Key_Up)), bold(key(Qt::Key_Down))),
                tr("Step a slice (pointer over a slice view)"));
    const std::vector<slice_commands::Preset>& presets = slice_commands::ctPresets();
    for (std::size_t i = 0; i < presets.size() && i < kPresetKeys.size(); ++i) {
        rows += row(bold(key(kPresetKeys[i])),
                    tr("Slice window: %1").arg(tr(presets[i].name).toHtmlEscaped()));
    }
    rows += row(bold(key(kFullRangeKey)), tr("Slice window: the volume's full range"));
    for (const LookFrom& look : kLookFrom) {
        QString name = QCoreApplication::translate("MainWindow", look.text);
        name.remove('&');
        rows += row(bold(key(look.digit, look.withCtrl)),
                    tr("Look from %1 (pointer over the 3D view)").arg(name.toHtmlEscaped()));
    }
    return rows;
}

}  // namespace

QString keyboardAndMousePage(const QMainWindow& window) {
    QString menus;
    std::set<const QAction*> seen;
    for (const QAction* top : window.menuBar()->actions()) {
        if (top->menu()) {
            menuRows(*top->menu(), nameOf(*top), seen, menus);
        }
    }
    for (const QToolBar* toolbar : window.findChildren<QToolBar*>()) {
        for (const QAction* action : toolbar->actions()) {
            if (!action->shortcuts().isEmpty() && seen.insert(action).second) {
                menus += row(keysOf(*action),
                             toolbar->windowTitle().toHtmlEscaped() + " &gt; " + nameOf(*action));
            }
        }
    }
    return QString(
               "<h3>%1</h3><table cellspacing=4>%2</table><h3>%3</h3>"
               "<p>%4</p><table cellspacing=4>%5</table>")
        .arg(tr("Keys of the menus and the toolbar"), menus, tr("Over the views"),
             tr("Keys over a view act on the view under the pointer."), viewRows());
}

QString aboutText(const QString& glRenderer) {
    const QString gl = glRenderer.isEmpty() ? tr("not used (the views draw on the CPU)")
                                            : glRenderer.toHtmlEscaped();
    return tr("<h3>Voxscope</h3><p>A volume viewer for CT, MRI and micro-CT.</p>"
              "<table><tr><td>Qt</td><td>%1</td></tr>"
              "<tr><td>OpenGL driver</td><td>%2</td></tr>"
              "<tr><td>ITK</td><td>%3</td></tr>"
              "<tr><td>GDCM</td><td>%4</td></tr></table>")
        .arg(QString::fromLatin1(qVersion()), gl, QStringLiteral(VOXSCOPE_ITK_VERSION),
             QStringLiteral(VOXSCOPE_GDCM_VERSION));
}

void addHelpMenu(QMainWindow& window, const QString& glRenderer) {
    QMenu* help = window.menuBar()->addMenu(tr("&Help"));
    QAction* keys = help->addAction(tr("&Keyboard and mouse"), &window, [&window] {
        auto* dialog = new QDialog(&window);
        dialog->setObjectName("keyboardAndMouseDialog");
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->setWindowTitle(tr("Keyboard and mouse"));
        auto* layout = new QVBoxLayout(dialog);
        auto* page = new QTextBrowser;
        page->setHtml(keyboardAndMousePage(window));
        layout->addWidget(page);
        auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
        QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
        layout->addWidget(buttons);
        dialog->resize(620, 560);
        dialog->show();
    });
    keys->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&About Voxscope"), &window, [&window, glRenderer] {
        QMessageBox::about(&window, tr("About Voxscope"), aboutText(glRenderer));
    });
}

}  // namespace voxscope::ui
