#include "ui/views/interaction/peak_pick.h"

#include <QElapsedTimer>
#include <QMouseEvent>

#include "ui/document/scene_document.h"

namespace voxscope::ui {

bool PeakPick::press(const ViewContext& context, const QMouseEvent& event) {
    if (event.button() != Qt::LeftButton || !(event.modifiers() & Qt::ControlModifier)) {
        return false;
    }
    QElapsedTimer clock;
    clock.start();
    const std::optional<double> value =
        context.document.valueShownAlong(context.view.rayAt(event.position()));
    if (!value) {
        return false;
    }
    context.view.addPeak(*value, clock, false);
    return true;
}

}  // namespace voxscope::ui
