#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>

#include "ui/views/interaction/interactions.h"
#include "ui/views/slice_canvas.h"

namespace voxscope::ui {

namespace {

class SliceRuler final : public ModifiedLeftGesture<Qt::ControlModifier> {
public:
    bool begin(const ViewContext& context, const QMouseEvent& event) override {
        m_pressAt = event.position();
        m_moved = false;
        m_from = context.view.sliceCanvas()->pixelAt(m_pressAt);
        context.view.setSliceRuler(std::pair(m_from, m_from));
        return true;
    }

    void drag(const ViewContext& context, const QMouseEvent& event) override {
        m_moved = m_moved || (event.position() - m_pressAt).manhattanLength() >=
                                 QApplication::startDragDistance();
        context.view.setSliceRuler(
            std::pair(m_from, context.view.sliceCanvas()->pixelAt(event.position())));
    }

    bool release(const ViewContext& context, const QMouseEvent& event) override {
        if (m_moved) {
            return true;
        }
        // A Ctrl + click, not a measurement: a peak at the value there, and no ruler of length 0.
        context.view.setSliceRuler(std::nullopt);
        if (const std::optional<double> value =
                context.view.sliceCanvas()->valueAt(event.position())) {
            context.view.addPeak(*value, QElapsedTimer(), true);
        }
        return true;
    }

    bool takesKey(const ViewContext& context, const QKeyEvent& event) const override {
        return event.key() == Qt::Key_Escape && context.view.sliceCanvas()->rulerMm().has_value();
    }

    bool key(const ViewContext& context, const QKeyEvent& event) override {
        if (!takesKey(context, event)) {
            return false;
        }
        context.view.setSliceRuler(std::nullopt);
        return true;
    }

private:
    QPointF m_pressAt;
    glm::dvec2 m_from{0.0};  // slice pixel position of the press
    bool m_moved = false;
};

}  // namespace

std::unique_ptr<ViewInteraction> makeSliceRuler() { return std::make_unique<SliceRuler>(); }

}  // namespace voxscope::ui
