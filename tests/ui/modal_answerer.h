#pragma once

// Answers the modal dialogs a test action opens, as a person would: a timer looks for the
// active modal widget while the dialog's own event loop runs, notes what it said, and presses
// a button.
#include <QApplication>
#include <QDialog>
#include <QImage>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>
#include <functional>
#include <vector>

namespace voxscope::test {

/// What a dialog said before it was answered.
struct SeenDialog {
    QString objectName;
    QString title;
    QString text;
    QImage picture;  // the dialog as drawn
};

/// Presses, in each modal QMessageBox that appears, the button `choose` picks (a null button:
/// the dialog is rejected). Other modal dialogs (file dialogs) are rejected; progress dialogs
/// are left alone.
/// Active from construction to destruction.
class ModalAnswerer {
public:
    using Choose = std::function<QAbstractButton*(QMessageBox&)>;

    explicit ModalAnswerer(Choose choose) : m_choose(std::move(choose)) {
        QObject::connect(&m_timer, &QTimer::timeout, [this] { answer(); });
        m_timer.start(20);
    }

    /// Presses the standard button `button`.
    static Choose press(QMessageBox::StandardButton button) {
        return [button](QMessageBox& box) { return box.button(button); };
    }
    /// Presses the button with this object name.
    static Choose pressNamed(const QString& name) {
        return [name](QMessageBox& box) { return box.findChild<QPushButton*>(name); };
    }

    const std::vector<SeenDialog>& seen() const { return m_seen; }

private:
    void answer() {
        if (m_answering) {
            return;  // `choose` may run an event loop of its own (QTest::qWait)
        }
        QWidget* modal = QApplication::activeModalWidget();
        // A progress dialog asks nothing and goes by itself; rejecting it would cancel a load.
        if (!modal || !modal->isVisible() || qobject_cast<QProgressDialog*>(modal)) {
            return;
        }
        auto* box = qobject_cast<QMessageBox*>(modal);
        m_seen.push_back({modal->objectName(), modal->windowTitle(), box ? box->text() : QString(),
                          modal->grab().toImage()});
        m_answering = true;
        QAbstractButton* button = box ? m_choose(*box) : nullptr;
        m_answering = false;
        if (button) {
            button->click();
        } else if (auto* dialog = qobject_cast<QDialog*>(modal)) {
            dialog->reject();
        } else {
            modal->close();
        }
    }

    Choose m_choose;
    bool m_answering = false;
    QTimer m_timer;
    std::vector<SeenDialog> m_seen;
};

}  // namespace voxscope::test
