#include "ui/shell/user_messages.h"

#include <QMessageBox>
#include <cstdio>

namespace voxscope::ui {

void UserMessages::warn(const QString& title, const QString& message) const {
    if (m_unattended) {
        std::fprintf(stderr, "voxscope: %s\n", qPrintable(message.simplified()));
        return;
    }
    QMessageBox::warning(m_parent, title, message);
}

}  // namespace voxscope::ui
