#pragma once

#include <QString>

class QWidget;

namespace voxscope::ui {

/// How warnings reach the user: a message box over the window, or, where nobody is there to
/// answer one (voxscope --screenshot), one line each on stderr, as the command line reports
/// (contracts section 4).
class UserMessages {
public:
    explicit UserMessages(QWidget* parent) : m_parent(parent) {}

    void setUnattended(bool unattended) { m_unattended = unattended; }
    bool unattended() const { return m_unattended; }
    /// The dialogs' parent.
    QWidget* parent() const { return m_parent; }

    void warn(const QString& title, const QString& message) const;

private:
    QWidget* m_parent;
    bool m_unattended = false;
};

}  // namespace voxscope::ui
