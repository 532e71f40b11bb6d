#include "ui/views/slice_view.h"

#include "ui/document/scene_document.h"
#include "ui/views/slice_canvas.h"
#include "ui/views/slice_selector.h"

namespace voxscope::ui {

SliceView::SliceView(SceneDocument& document, std::size_t view, QWidget* viewport)
    : QObject(viewport), m_document(document), m_view(view), m_canvas(new SliceCanvas(viewport)) {
    auto* selector = new SliceSelector(m_document, view, viewport);
    m_selector = selector;
    connect(selector, &SliceSelector::planeChosen, this, &SliceView::planeChosen);
    for (const auto changed :
         {&SceneDocument::volumeChanged, &SceneDocument::sliceViewsChanged,
          &SceneDocument::sliceDisplayChanged, &SceneDocument::transferFunctionChanged}) {
        connect(&m_document, changed, this, &SliceView::show);
    }
    connect(&m_document, &SceneDocument::crosshairChanged, this, [this] {
        followCrosshair();
        show();  // the crosshair's lines
    });
    show();
}

core::SliceFrame SliceView::frame() const {
    const core::SliceState& slices = m_document.slices();
    const core::SliceViewChoice& choice = slices.views[m_view];
    core::SliceFrame frame;
    frame.volume = m_document.loadedVolume().volume;
    frame.volumeVersion = m_document.volumeVersion();
    frame.axis = choice.axis;
    if (frame.volume && frame.axis) {
        frame.plane = core::slicePlaneAt(*frame.volume, *frame.axis, choice.positionMm);
    }
    frame.window = m_document.sliceWindow();
    frame.throughTransferFunction = slices.display.throughTransferFunction;
    if (frame.throughTransferFunction) {
        frame.transferFunction = m_document.transferFunction();
        frame.transferVersion = m_document.transferVersion();
        frame.valueDomain = m_document.valueDomain();
    }
    frame.crosshair = slices.crosshair;
    frame.ruler = m_ruler;
    return frame;
}

void SliceView::show() {
    core::SliceFrame next = frame();
    if (next.axis != m_canvas->axis()) {
        m_ruler.reset();  // measured on another plane
        next.ruler.reset();
    }
    m_canvas->draw(std::move(next));
}

void SliceView::setRuler(std::optional<std::pair<glm::dvec2, glm::dvec2>> ruler) {
    m_ruler = ruler;
    show();
}

void SliceView::followCrosshair() {
    const auto& volume = m_document.loadedVolume().volume;
    const auto& crosshair = m_document.slices().crosshair;
    const auto axis = m_canvas->axis();
    if (volume && axis && crosshair) {
        const core::SlicePlane through = core::slicePlaneThrough(*volume, *axis, *crosshair);
        m_document.setSliceView(m_view, {axis, through.position});
    }
}

}  // namespace voxscope::ui
