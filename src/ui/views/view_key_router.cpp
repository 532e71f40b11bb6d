#include "ui/views/view_key_router.h"

#include <QApplication>
#include <QCursor>
#include <QKeyEvent>
#include <algorithm>

#include "ui/views/viewport_widget.h"

namespace voxscope::ui {

ViewKeyRouter::ViewKeyRouter(std::vector<ViewportWidget*> views, QObject* parent)
    : QObject(parent), m_views(std::move(views)) {
    qApp->installEventFilter(this);
}

ViewportWidget* ViewKeyRouter::viewUnderCursor() const {
    for (QWidget* widget = QApplication::widgetAt(QCursor::pos()); widget;
         widget = widget->parentWidget()) {
        const auto view = std::find(m_views.begin(), m_views.end(), widget);
        if (view != m_views.end()) {
            return (*view)->isVisible() ? *view : nullptr;
        }
    }
    return nullptr;
}

bool ViewKeyRouter::eventFilter(QObject* watched, QEvent* event) {
    const QEvent::Type type = event->type();
    if ((type != QEvent::ShortcutOverride && type != QEvent::KeyPress) ||
        !watched->isWidgetType() || QApplication::activePopupWidget()) {
        return false;
    }
    ViewportWidget* view = viewUnderCursor();
    // Only for keys pressed in the views' own window (not in a dialog in front of it).
    if (!view || static_cast<QWidget*>(watched)->window() != view->window()) {
        return false;
    }
    const auto& key = *static_cast<QKeyEvent*>(event);
    if (type == QEvent::ShortcutOverride) {
        if (!view->takesKey(key)) {
            return false;
        }
        event->accept();  // no shortcut; the key press follows, to the focus widget
        return true;
    }
    if (!view->handleKey(key)) {
        return false;
    }
    event->accept();
    return true;
}

}  // namespace voxscope::ui
