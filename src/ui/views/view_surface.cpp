#include "ui/views/view_surface.h"

namespace voxscope::ui {

ViewSurface::ViewSurface(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_TransparentForMouseEvents);  // the view handles its own input
    setFocusPolicy(Qt::NoFocus);
}

}  // namespace voxscope::ui
