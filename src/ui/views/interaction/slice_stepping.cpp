#include <QKeyEvent>
#include <QWheelEvent>

#include "ui/views/interaction/interactions.h"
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

class SliceStepping final : public ViewInteraction {
public:
    bool wheel(const ViewContext& context, const QWheelEvent& event) override {
        slice_commands::step(context.document, sliceViewOf(context), *context.view.sliceCanvas(),
                             event.angleDelta().y() / 120);
        return true;
    }

    bool takesKey(const ViewContext&, const QKeyEvent& event) const override {
        return stepOf(event) != 0;
    }

    bool key(const ViewContext& context, const QKeyEvent& event) override {
        const int slices = stepOf(event);
        if (slices == 0) {
            return false;
        }
        slice_commands::step(context.document, sliceViewOf(context), *context.view.sliceCanvas(),
                             slices);
        return true;
    }
};

}  // namespace

std::unique_ptr<ViewInteraction> makeSliceStepping() { return std::make_unique<SliceStepping>(); }

}  // namespace voxscope::ui
