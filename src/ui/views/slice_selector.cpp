#include "ui/views/slice_selector.h"

#include <QSignalBlocker>

#include "ui/document/scene_document.h"

namespace voxscope::ui {

SliceSelector::SliceSelector(SceneDocument& document, std::size_t view, QWidget* parent)
    : QComboBox(parent), m_document(document), m_view(view) {
    setObjectName("sliceSelector");
    setToolTip(tr("What this view shows: the scene, or a slice of the volume"));
    addItem(tr("Scene"));
    for (const char* name : {QT_TR_NOOP("Axial"), QT_TR_NOOP("Coronal"), QT_TR_NOOP("Sagittal"),
                             QT_TR_NOOP("i plane"), QT_TR_NOOP("j plane"), QT_TR_NOOP("k plane")}) {
        addItem(tr(name));
    }
    connect(this, &QComboBox::currentIndexChanged, this, &SliceSelector::choose);
    connect(&m_document, &SceneDocument::sliceViewsChanged, this, &SliceSelector::showChoice);
}

// Item 1 + n is SliceAxis n. A new plane shows the slice through the crosshair, or the middle
// one.
void SliceSelector::choose(int item) {
    core::SliceViewChoice choice;
    const auto& volume = m_document.loadedVolume().volume;
    const auto& crosshair = m_document.slices().crosshair;
    if (item != 0) {
        choice.axis = core::SliceAxis(item - 1);
        if (volume && crosshair) {
            choice.positionMm = core::slicePlaneThrough(*volume, *choice.axis, *crosshair).position;
        }
    }
    m_document.setSliceView(m_view, choice);
    if (item != 0) {
        emit planeChosen();
    }
}

void SliceSelector::showChoice() {
    const auto& axis = m_document.slices().views[m_view].axis;
    const QSignalBlocker blocker(this);
    setCurrentIndex(axis ? 1 + int(*axis) : 0);
}

}  // namespace voxscope::ui
