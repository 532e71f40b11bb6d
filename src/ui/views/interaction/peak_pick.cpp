#include <QElapsedTimer>
#include <QMouseEvent>

#include "ui/document/scene_document.h"
#include "ui/views/interaction/interactions.h"

namespace voxscope::ui {

namespace {

class PeakPick final : public ModifiedLeftGesture<Qt::ControlModifier> {
public:
    bool begin(const ViewContext& context, const QMouseEvent& event) override {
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
};

}  // namespace

std::unique_ptr<ViewInteraction> makePeakPick() { return std::make_unique<PeakPick>(); }

}  // namespace voxscope::ui
