#pragma once

// The ways of using the mouse and the keys in a view, each defined in its own .cpp. A view
// offers events to them through its InteractionList in the order it adds them; CutHandles,
// which the view also asks to draw its overlay, has a header of its own.
#include <QMouseEvent>
#include <memory>

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// A gesture of the left button with a modifier held (others may be held too), which the
/// modifier tells apart from a plain left drag: the press goes to begin(), and the release ends
/// it unless the gesture says more.
template <Qt::KeyboardModifier modifier>
class ModifiedLeftGesture : public ViewInteraction {
public:
    bool press(const ViewContext& context, const QMouseEvent& event) final {
        return event.button() == Qt::LeftButton && (event.modifiers() & modifier) &&
               begin(context, event);
    }
    bool release(const ViewContext&, const QMouseEvent&) override { return true; }

protected:
    /// Whether the gesture starts with this press; one that does not leaves it to the others.
    virtual bool begin(const ViewContext& context, const QMouseEvent& event) = 0;
};

/// Ctrl + click on the volume in a 3D picture: a transfer-function peak at the value its ray
/// shows most (SceneDocument::valueShownAlong), the next frame timed from the click. A click
/// whose ray misses the volume is left to the others.
std::unique_ptr<ViewInteraction> makePeakPick();

/// Shift + click in the perspective view while slice views show the volume: the crosshair to
/// where the ray first sees the volume, as picking finds it (the slices step there). A ray that
/// sees none is left to the others.
std::unique_ptr<ViewInteraction> makeCrosshairPick();

/// A left click selects what the picture shows there (SceneDocument::pick), or nothing; with
/// the Move or Turn tool a drag that starts on a node moves it in the plane facing the camera,
/// or turns it on an arcball about its origin, one undo step per drag.
std::unique_ptr<ViewInteraction> makeNodeManipulator();

/// The camera: a right drag orbits (perspective) or pans (the 2D views); a middle drag or
/// Shift + right drag pans; the wheel zooms. Over the perspective view, 1, 3 and 7 (with Ctrl
/// the opposite side) look from the front, the left and the top (kLookFrom).
std::unique_ptr<ViewInteraction> makeCameraNavigation();

/// Over a slice, a Shift + left drag (3D Slicer's habit) moves the crosshair with the mouse, and
/// the other slice views step to the slices through it.
std::unique_ptr<ViewInteraction> makeSliceCrosshairDrag();

/// Over a slice, a Ctrl + left drag measures a line in mm (drawn with the slice until Escape
/// or another plane); a Ctrl + click (press and release in place) asks for a transfer-function
/// peak at the value under it instead.
std::unique_ptr<ViewInteraction> makeSliceRuler();

/// Over a slice: a left drag sets window (across) and level (up and down), as in Slicer and
/// OsiriX, one undo step per drag; a click (press and release in place) moves the crosshair
/// there. Keys 1-4 give the CT presets, 0 the full range.
std::unique_ptr<ViewInteraction> makeSliceWindowing();

/// Over a slice, the wheel and Page Up / Page Down (or the arrows up and down) step a slice.
std::unique_ptr<ViewInteraction> makeSliceStepping();

}  // namespace voxscope::ui
