#include <QMouseEvent>

#include "ui/views/interaction/interactions.h"
#include "ui/views/interaction/slice_commands.h"

namespace voxscope::ui {

namespace {

class SliceCrosshairDrag final : public ModifiedLeftGesture<Qt::ShiftModifier> {
public:
    bool begin(const ViewContext& context, const QMouseEvent& event) override {
        drag(context, event);
        return true;
    }
    void drag(const ViewContext& context, const QMouseEvent& event) override {
        slice_commands::moveCrosshairTo(context.document, *context.view.sliceCanvas(),
                                        event.position());
    }
};

}  // namespace

std::unique_ptr<ViewInteraction> makeSliceCrosshairDrag() {
    return std::make_unique<SliceCrosshairDrag>();
}

}  // namespace voxscope::ui
