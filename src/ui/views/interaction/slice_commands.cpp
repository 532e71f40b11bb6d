#include "ui/views/interaction/slice_commands.h"

#include <QAction>
#include <QCoreApplication>
#include <QMenu>
#include <algorithm>

#include "ui/document/scene_document.h"
#include "ui/views/interaction/slice_keys.h"
#include "ui/views/slice_canvas.h"

namespace voxscope::ui::slice_commands {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("SliceCanvas", text); }

}  // namespace

const std::vector<Preset>& ctPresets() {
    static const std::vector<Preset> presets{{QT_TR_NOOP("CT brain"), {80.0, 40.0}},
                                             {QT_TR_NOOP("CT bone"), {2000.0, 500.0}},
                                             {QT_TR_NOOP("CT lung"), {1500.0, -600.0}},
                                             {QT_TR_NOOP("CT abdomen"), {400.0, 40.0}}};
    return presets;
}

void step(SceneDocument& document, std::size_t view, const SliceCanvas& canvas, int slices) {
    if (!canvas.axis() || !canvas.hasSlice()) {
        return;
    }
    const core::SlicePlane& plane = canvas.plane();
    const int next = std::clamp(plane.index + slices, 0, plane.count - 1);
    if (next != plane.index) {
        document.setSliceView(view,
                              {canvas.axis(), plane.position + (next - plane.index) * plane.step});
    }
}

void setWindowLevel(SceneDocument& document, core::WindowLevel window, MergeKey mergeKey) {
    core::SliceDisplay display = document.slices().display;
    display.window = core::WindowLevel{std::max(window.width, 1e-6), window.level};
    document.setSliceDisplay(display, mergeKey);
}

void applyPreset(SceneDocument& document, std::size_t index) {
    setWindowLevel(document, ctPresets().at(index).window);
}

void applyFullRange(SceneDocument& document) {
    const auto& volume = document.loadedVolume().volume;
    if (volume) {
        setWindowLevel(document, core::defaultWindowLevel(*volume));
    }
}

void applyAutomatic(SceneDocument& document) {
    core::SliceDisplay display = document.slices().display;
    display.window.reset();
    document.setSliceDisplay(display);
}

void setThroughTransferFunction(SceneDocument& document, bool through) {
    core::SliceDisplay display = document.slices().display;
    display.throughTransferFunction = through;
    document.setSliceDisplay(display);
}

void moveCrosshairTo(SceneDocument& document, const SliceCanvas& canvas, QPointF point) {
    if (canvas.shows(point)) {
        document.setCrosshair(core::patientAtPixel(canvas.plane(), canvas.pixelAt(point)));
    }
}

void addMenuEntries(QMenu& menu, SceneDocument& document) {
    const auto& presets = ctPresets();
    for (std::size_t i = 0; i < presets.size(); ++i) {
        QAction* action = menu.addAction(QString("%1 (W %2, L %3)")
                                             .arg(tr(presets[i].name))
                                             .arg(presets[i].window.width)
                                             .arg(presets[i].window.level),
                                         &menu, [&document, i] { applyPreset(document, i); });
        action->setShortcut(kPresetKeys[i]);
    }
    menu.addAction(tr("Full range"), &menu, [&document] { applyFullRange(document); })
        ->setShortcut(kFullRangeKey);
    menu.addAction(QString(tr("Automatic (the histogram's %1 to %2 %)"))
                       .arg(100.0 * core::kRobustLowFraction)
                       .arg(100.0 * core::kRobustHighFraction),
                   &menu, [&document] { applyAutomatic(document); });
    menu.addSeparator();
    QAction* through = menu.addAction(tr("Show through the transfer function"));
    through->setCheckable(true);
    through->setChecked(document.slices().display.throughTransferFunction);
    QObject::connect(through, &QAction::toggled, &menu,
                     [&document](bool on) { setThroughTransferFunction(document, on); });
}

}  // namespace voxscope::ui::slice_commands
