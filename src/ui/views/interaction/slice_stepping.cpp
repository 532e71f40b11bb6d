#include "ui/views/interaction/slice_stepping.h"

#include <QKeyEvent>
#include <QWheelEvent>

#include "ui/views/interaction/slice_commands.h"
#include "ui/views/slice_canvas.h"

namespace voxscope::ui {

namespace {

// Slices a key steps by, or 0 for a key that does not step.
int stepOf(const QKeyEvent& event) {
    switch (event.key()) {
        case Qt::Key_PageUp:
        case Qt::Key_Up:
            return 1;
        case Qt::Key_PageDown:
        case Qt::Key_Down:
            return -1;
        default:
            return 0;
    }
}

// Which 2D view the context's is (0 top, 1 front, 2 side), as the document counts them.
std::size_t sliceViewOf(const ViewContext& context) {
    return std::size_t(context.view.camera().kind) - 1;
}

}  // namespace

bool SliceStepping::wheel(const ViewContext& context, const QWheelEvent& event) {
    slice_commands::step(context.document, sliceViewOf(context), *context.view.sliceCanvas(),
                         event.angleDelta().y() / 120);
    return true;
}

bool SliceStepping::takesKey(const ViewContext&, const QKeyEvent& event) const {
    return stepOf(event) != 0;
}

bool SliceStepping::key(const ViewContext& context, const QKeyEvent& event) {
    const int slices = stepOf(event);
    if (slices == 0) {
        return false;
    }
    slice_commands::step(context.document, sliceViewOf(context), *context.view.sliceCanvas(),
                         slices);
    return true;
}

}  // namespace voxscope::ui
