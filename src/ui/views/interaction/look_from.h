#pragma once

#include <Qt>
#include <array>

namespace voxscope::ui {

/// The six standard views of a scan for the perspective camera (contracts section 5's world
/// axes: front is anterior). View > Look from gives them the patient direction's letter, which
/// works wherever the cursor is; Blender's keys (1, 3, 7, with Ctrl the opposite side) turn the
/// perspective view under the cursor (a slice view's 1-4 are its windows).
struct LookFrom {
    const char* text;  // translated in the MainWindow context
    Qt::Key letter;
    Qt::Key digit;
    bool withCtrl;
    float azimuthDeg, elevationDeg;
};

inline constexpr std::array<LookFrom, 6> kLookFrom{{
    {QT_TRANSLATE_NOOP("MainWindow", "&Anterior (front)"), Qt::Key_A, Qt::Key_1, false, 0, 0},
    {QT_TRANSLATE_NOOP("MainWindow", "&Posterior (back)"), Qt::Key_P, Qt::Key_1, true, 180, 0},
    {QT_TRANSLATE_NOOP("MainWindow", "&Left (side)"), Qt::Key_L, Qt::Key_3, false, 90, 0},
    {QT_TRANSLATE_NOOP("MainWindow", "&Right"), Qt::Key_R, Qt::Key_3, true, -90, 0},
    {QT_TRANSLATE_NOOP("MainWindow", "&Superior (top)"), Qt::Key_S, Qt::Key_7, false, 0, 89},
    {QT_TRANSLATE_NOOP("MainWindow", "&Inferior (bottom)"), Qt::Key_I, Qt::Key_7, true, 0, -89},
}};

}  // namespace voxscope::ui
