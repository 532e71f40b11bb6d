// A monkey test: the main window driven by a fixed-seed random sequence of clicks, drags, wheel
// turns, key presses, typing, menu actions and volume loads for VOXSCOPE_MONKEY_SECONDS
// (default 60). It passes when nothing crashed and the window still works; built with
// -DVOXSCOPE_SANITIZE=ON it also fails on any AddressSanitizer or UBSan report.
//
// Modal dialogs (the unsaved-changes question, file dialogs, error messages, the progress
// dialog) are answered by a timer that runs inside their event loops: a message box gets one
// of its buttons at random, any other dialog is rejected, so file dialogs return no file. The
// seed (VOXSCOPE_MONKEY_SEED) is printed first, and the action counts at the end.

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <cstdio>
#include <map>
#include <random>

#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/transfer_function_panel.h"

namespace voxscope::ui {
namespace {

constexpr std::uint32_t kDefaultSeed = 20240611;

double monkeySeconds() {
    bool ok = false;
    const double seconds = qEnvironmentVariable("VOXSCOPE_MONKEY_SECONDS").toDouble(&ok);
    return ok && seconds > 0 ? seconds : 60.0;
}

std::uint32_t monkeySeed() {
    bool ok = false;
    const std::uint32_t seed = qEnvironmentVariable("VOXSCOPE_MONKEY_SEED").toUInt(&ok);
    return ok ? seed : kDefaultSeed;
}

// Messages Qt printed: reported at the end; a critical one fails the test.
QStringList g_warnings;
QStringList g_criticals;
void recordMessage(QtMsgType type, const QMessageLogContext&, const QString& text) {
    if (type == QtWarningMsg) {
        g_warnings << text;
    } else if (type == QtCriticalMsg || type == QtFatalMsg) {
        g_criticals << text;
    }
}

// Answers every modal dialog while it runs its own event loop (see the top of the file), and
// closes popups (menus, combo-box lists) a while after they open, as a click elsewhere would.
class DialogAnswerer {
public:
    explicit DialogAnswerer(std::uint32_t seed) : m_random(seed) {
        QObject::connect(&m_timer, &QTimer::timeout, [this] { answer(); });
        m_timer.start(25);
    }
    int answered() const { return m_answered; }

private:
    void answer() {
        if (QWidget* popup = QApplication::activePopupWidget(); popup && ++m_popupTicks > 8) {
            popup->close();
            m_popupTicks = 0;
        }
        QWidget* modal = QApplication::activeModalWidget();
        if (!modal || !modal->isVisible()) {
            return;
        }
        ++m_answered;
        if (auto* box = qobject_cast<QMessageBox*>(modal); box && !box->buttons().isEmpty()) {
            const QList<QAbstractButton*> buttons = box->buttons();
            buttons[int(m_random() % std::uint32_t(buttons.size()))]->click();
        } else if (auto* dialog = qobject_cast<QDialog*>(modal)) {
            dialog->reject();
        } else {
            modal->close();
        }
    }

    std::mt19937 m_random;
    QTimer m_timer;
    int m_answered = 0;
    int m_popupTicks = 0;
};

class Monkey {
public:
    Monkey(MainWindow& window, std::uint32_t seed) : m_window(window), m_random(seed) {}

    void step() {
        if (!m_window.isVisible()) {
            m_window.show();  // nothing should close it (Quit is left out), but carry on if so
            ++m_counts["window shown again"];
        }
        if (!m_window.isActiveWindow()) {
            // A closed dialog leaves no window active (Xvfb has no window manager to pass it
            // on), and keys would then reach no focus widget.
            m_window.activateWindow();
        }
        const int dice = uniform(0, 99);
        if (dice < 30) {
            viewportDrag();
        } else if (dice < 40) {
            viewportClickOrWheel();
        } else if (dice < 60) {
            clickAnywhere();
        } else if (dice < 72) {
            pressKey();
        } else if (dice < 84) {
            triggerAction();
        } else if (dice < 90) {
            strokeTransferFunction();
        } else if (dice < 94) {
            typeText();
        } else if (dice < 97) {
            openVolume();
        } else {
            resizeWindow();
        }
        QCoreApplication::processEvents();
        ++m_steps;
    }

    int steps() const { return m_steps; }
    const std::map<std::string, int>& counts() const { return m_counts; }

private:
    int uniform(int low, int high) {
        return std::uniform_int_distribution<int>(low, high)(m_random);
    }
    template <class T>
    const T& pick(const QList<T>& items) {
        return items[uniform(0, int(items.size()) - 1)];
    }

    // The menus' and the toolbar's actions as they are now: some come and go (Open recent is
    // rebuilt after every save), so a list kept from the start would hold deleted ones.
    QList<QAction*> currentActions() {
        QList<QAction*> actions;
        for (QAction* menu : m_window.menuBar()->actions()) {
            collectActions(menu->menu(), actions);
        }
        for (QToolBar* toolbar : m_window.findChildren<QToolBar*>()) {
            for (QAction* action : toolbar->actions()) {
                if (!action->isSeparator()) {
                    actions << action;
                }
            }
        }
        return actions;
    }
    static void collectActions(QMenu* menu, QList<QAction*>& actions) {
        if (!menu) {
            return;
        }
        for (QAction* action : menu->actions()) {
            if (action->menu()) {
                collectActions(action->menu(), actions);
            } else if (!action->isSeparator() && action->text() != "&Quit") {
                actions << action;
            }
        }
    }

    QWindow* window() { return m_window.windowHandle(); }
    // A widget's point in the window's coordinates, kept inside the window as the windowing
    // system knows it (right after a resize it may not have caught up with the widget).
    QPoint inWindow(QWidget* widget, QPoint local) {
        const QPoint at = widget->mapTo(&m_window, local);
        const QSize size = window()->size();
        return {std::clamp(at.x(), 0, size.width() - 1), std::clamp(at.y(), 0, size.height() - 1)};
    }
    QPoint randomPointIn(QWidget* widget) {
        return {uniform(0, std::max(0, widget->width() - 1)),
                uniform(0, std::max(0, widget->height() - 1))};
    }
    Qt::KeyboardModifiers randomModifiers() {
        const int dice = uniform(0, 9);
        return dice < 6   ? Qt::NoModifier
               : dice < 8 ? Qt::ShiftModifier
               : dice < 9 ? Qt::ControlModifier
                          : Qt::AltModifier;
    }
    Qt::MouseButton randomButton() {
        const int dice = uniform(0, 9);
        return dice < 5 ? Qt::LeftButton : dice < 8 ? Qt::RightButton : Qt::MiddleButton;
    }

    // Press, moves and release inside one widget, through the window as a real mouse would.
    void dragIn(QWidget* widget, Qt::MouseButton button, Qt::KeyboardModifiers modifiers,
                int moves) {
        QPointer<QWidget> guard(widget);
        QPoint at = randomPointIn(widget);
        QTest::mouseEvent(QTest::MousePress, window(), button, modifiers, inWindow(widget, at));
        for (int i = 0; i < moves && guard && guard->isVisible(); ++i) {
            at += QPoint(uniform(-40, 40), uniform(-40, 40));
            at.setX(std::clamp(at.x(), 0, widget->width() - 1));
            at.setY(std::clamp(at.y(), 0, widget->height() - 1));
            QTest::mouseEvent(QTest::MouseMove, window(), Qt::NoButton, modifiers,
                              inWindow(widget, at));
        }
        if (guard) {
            QTest::mouseEvent(QTest::MouseRelease, window(), button, modifiers,
                              inWindow(widget, at));
        }
    }

    ViewportWidget* randomViewport() {
        QList<ViewportWidget*> visible;
        for (int i = 0; i < 4; ++i) {
            if (m_window.viewport(i)->isVisible()) {
                visible << m_window.viewport(i);
            }
        }
        return visible.isEmpty() ? nullptr : pick(visible);
    }

    void viewportDrag() {
        if (ViewportWidget* view = randomViewport()) {
            dragIn(view, randomButton(), randomModifiers(), uniform(1, 12));
            ++m_counts["viewport drag"];
        }
    }

    void viewportClickOrWheel() {
        ViewportWidget* view = randomViewport();
        if (!view) {
            return;
        }
        const QPoint at = inWindow(view, randomPointIn(view));
        if (uniform(0, 1) == 0) {
            QTest::mouseClick(window(), randomButton(), randomModifiers(), at);
            ++m_counts["viewport click"];
        } else {
            // A wheel event, as the windowing system would deliver it.
            QWheelEvent wheel(at, view->mapToGlobal(view->mapFrom(&m_window, at)), QPoint(),
                              QPoint(0, 120 * uniform(-3, 3)), Qt::NoButton, randomModifiers(),
                              Qt::NoScrollPhase, false);
            QApplication::sendEvent(view, &wheel);
            ++m_counts["viewport wheel"];
        }
    }

    // Anywhere in the window: menus, toolbar, docks and their title bars, panels. Press and
    // release at one point, so no drag-and-drop (whose loop waits for a real mouse) starts.
    void clickAnywhere() {
        const QPoint at = inWindow(&m_window, randomPointIn(&m_window));
        if (uniform(0, 4) == 0) {
            QTest::mouseDClick(window(), Qt::LeftButton, Qt::NoModifier, at);
            ++m_counts["double click"];
        } else {
            QTest::mouseClick(window(), uniform(0, 5) == 0 ? Qt::RightButton : Qt::LeftButton,
                              randomModifiers(), at);
            ++m_counts["click"];
        }
    }

    void pressKey() {
        static const QList<QKeyCombination> keys = {Qt::Key_Q,
                                                    Qt::Key_W,
                                                    Qt::Key_E,
                                                    Qt::Key_F,
                                                    Qt::Key_Home,
                                                    Qt::Key_1,
                                                    Qt::Key_3,
                                                    Qt::Key_7,
                                                    Qt::Key_F4,
                                                    Qt::Key_Delete,
                                                    Qt::Key_Escape,
                                                    Qt::Key_Return,
                                                    Qt::Key_Tab,
                                                    Qt::Key_Space,
                                                    Qt::Key_Up,
                                                    Qt::Key_Down,
                                                    Qt::Key_Left,
                                                    Qt::Key_Right,
                                                    Qt::Key_F2,
                                                    Qt::Key_PageUp,
                                                    Qt::CTRL | Qt::Key_Z,
                                                    Qt::CTRL | Qt::SHIFT | Qt::Key_Z,
                                                    Qt::CTRL | Qt::Key_Y,
                                                    Qt::CTRL | Qt::Key_D,
                                                    Qt::CTRL | Qt::Key_N,
                                                    Qt::CTRL | Qt::Key_S,
                                                    Qt::CTRL | Qt::Key_A};
        const QKeyCombination key = pick(keys);
        QTest::keyClick(window(), key.key(), key.keyboardModifiers());
        ++m_counts["key"];
    }

    void triggerAction() {
        QAction* action = pick(currentActions());
        if (action->isEnabled()) {
            action->trigger();
            ++m_counts["menu action"];
        }
    }

    void strokeTransferFunction() {
        TransferFunctionEditor* editor = m_window.transferFunctionPanel()->editor();
        if (editor->isVisible()) {
            dragIn(editor, Qt::LeftButton, Qt::NoModifier, uniform(1, 8));
            ++m_counts["transfer-function stroke"];
        }
    }

    void typeText() {
        static const QString characters = "0123456789.-abcXYZ ";
        QString text;
        for (int i = uniform(1, 6); i > 0; --i) {
            text += characters[uniform(0, int(characters.size()) - 1)];
        }
        QWidget* focus = QApplication::focusWidget();
        QTest::keyClicks(focus ? focus : &m_window, text);
        QTest::keyClick(focus ? focus : &m_window, uniform(0, 1) ? Qt::Key_Return : Qt::Key_Tab);
        ++m_counts[focus ? "typing" : "typing without focus"];
    }

    void openVolume() {
        static const QList<QString> sources = {"phantom:marschner-lobb:24",
                                               "phantom:shepp-logan-modified:32",
                                               "phantom:shepp-logan:20", "phantom:nonsense"};
        m_window.openVolume(pick(sources), true);
        ++m_counts["open volume"];
    }

    void resizeWindow() {
        m_window.resize(uniform(500, 1400), uniform(400, 1000));
        // Until the windowing system has the new size (or it keeps the old one: a size below
        // the docks' minimum).
        (void)QTest::qWaitFor([this] { return window()->size() == m_window.size(); }, 500);
        ++m_counts["resize"];
    }

    MainWindow& m_window;
    std::mt19937 m_random;
    std::map<std::string, int> m_counts;
    int m_steps = 0;
};

TEST(Monkey, RandomInputForAWhileCrashesNothing) {
    const double seconds = monkeySeconds();
    const std::uint32_t seed = monkeySeed();
    std::printf("monkey: seed %u (VOXSCOPE_MONKEY_SEED), %.0f s (VOXSCOPE_MONKEY_SECONDS)\n", seed,
                seconds);
    std::fflush(stdout);
    g_warnings.clear();
    g_criticals.clear();
    const QtMessageHandler previous = qInstallMessageHandler(recordMessage);
    QApplication::setQuitOnLastWindowClosed(false);
    {
        // Saves go to a scratch folder: File > Save writes there for real.
        const QTemporaryDir scratch;
        MainWindow window;
        window.resize(1000, 750);
        window.show();
        std::printf("monkey: the views draw %s\n",
                    window.cpuReason().isEmpty() ? "with OpenGL" : "on the CPU");
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        window.activateWindow();  // keys go to its focus widget
        EXPECT_TRUE(QTest::qWaitForWindowActive(&window));
        QSignalSpy finished(window.volumeLoader(), &VolumeLoader::finished);
        window.openStartupVolume("phantom:shepp-logan-modified:48");
        ASSERT_TRUE(finished.wait(30000));
        window.document().save(scratch.filePath("monkey.json"), {});

        DialogAnswerer answerer(seed + 1);
        Monkey monkey(window, seed);
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < qint64(seconds * 1000)) {
            monkey.step();
        }
        // Still working: the loader settles, every edit undoes and redoes, a frame draws.
        EXPECT_TRUE(QTest::qWaitFor([&] { return !window.volumeLoader()->isRunning(); }, 30000));
        QUndoStack& undo = window.document().undoStack();
        const int index = undo.index();
        undo.setIndex(0);
        undo.setIndex(undo.count());
        undo.setIndex(index);
        window.show();
        window.viewport(0)->grabFramebuffer();

        std::printf("monkey: %d actions in %.1f s, %d dialogs answered, %d undo steps;",
                    monkey.steps(), double(clock.elapsed()) / 1000.0, answerer.answered(),
                    undo.count());
        for (const auto& [kind, count] : monkey.counts()) {
            std::printf(" %s %d,", kind.c_str(), count);
        }
        std::printf("\nmonkey: %d Qt warnings\n", int(g_warnings.size()));
        for (int i = 0; i < std::min<int>(int(g_warnings.size()), 10); ++i) {
            std::printf("  %s\n", qPrintable(g_warnings[i]));
        }
        std::fflush(stdout);  // before the window goes: a sanitizer report ends the process
        undo.setClean();
        window.close();
    }
    qInstallMessageHandler(previous);
    EXPECT_TRUE(g_criticals.isEmpty()) << g_criticals.join("\n").toStdString();
}

}  // namespace
}  // namespace voxscope::ui
