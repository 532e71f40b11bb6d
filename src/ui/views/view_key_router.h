#pragma once

#include <QObject>
#include <vector>

namespace voxscope::ui {

class ViewportWidget;

/// Gives a key to the view under the cursor, before the window's shortcuts and the widget
/// with the keyboard focus (a text field in a dock, another view) see it: a key that view's
/// interaction objects take reaches nobody else. Keys it does not take go their usual way.
/// Installed on the application; only while no popup or other window is in front of the views.
class ViewKeyRouter final : public QObject {
    Q_OBJECT
public:
    ViewKeyRouter(std::vector<ViewportWidget*> views, QObject* parent);

    /// The visible view of these under the cursor, or null.
    ViewportWidget* viewUnderCursor() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    std::vector<ViewportWidget*> m_views;
};

}  // namespace voxscope::ui
