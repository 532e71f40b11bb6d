#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "core/io/slicer_presets.h"
#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/histogram.h"
#include "core/volume/volume.h"

namespace voxscope::ui {

/// One entry of the preset gallery: the automatic function, the default ramp, or a
/// presets.xml VolumeProperty (Voxscope's own or one the user loaded).
struct TransferPreset {
    enum class Kind { Automatic, Ramp, Slicer };
    Kind kind = Kind::Slicer;
    QString name;
    QString origin;                       // "Voxscope", or the presets.xml it was read from
    core::SlicerVolumeProperty property;  // Kind::Slicer only
};

/// What a preset gives one volume: the function over the volume's default value domain, and the
/// lighting of a preset that has its own (Slicer's shade, ambient, diffuse, specular).
struct PresetLook {
    core::TransferFunction function;
    std::optional<core::SlicerShading> shading;
    std::optional<core::DataRange> range;  // none: the volume's default range
    /// A Slicer preset's gradient opacity (disabled where it has none); none for the other
    /// kinds, which leave the settings' own.
    std::optional<core::GradientOpacity> gradientOpacity;
};

/// The gallery's first entries: Automatic, the default ramp, then presets/voxscope-presets.xml
/// (embedded into the binary).
std::vector<TransferPreset> builtInPresets();
/// The presets of a Slicer presets.xml, named after its file. Throws core::InputError.
std::vector<TransferPreset> readPresetFile(const QString& path);

/// The automatic function of a volume whose histogram over its default domain is `histogram`
/// (computed here when null or not over that domain).
core::TransferFunction automaticFunction(const core::Volume& volume,
                                         const core::Histogram* histogram = nullptr);
/// The preset sampled on the volume's default value domain in its data units.
PresetLook presetLook(const TransferPreset& preset, const core::Volume& volume,
                      const core::Histogram* histogram = nullptr);
/// settings with a preset's lighting: shading on or off as it says, and its Phong material.
core::RenderSettings withShading(core::RenderSettings settings, const core::SlicerShading& shading);
/// settings with what a look brings besides its function: its lighting (withShading) and its
/// gradient opacity, where it has them.
core::RenderSettings withLook(core::RenderSettings settings, const PresetLook& look);

/// The application's --tf: "auto", a Slicer presets.xml (the preset named presetName, or the
/// first), or a ParaView preset (.json; presetName picks one of several), over the range
/// --tf-range chooses (as `voxscope render` reads them: LO,HI, or `file` for a preset's own x
/// values in data units). `volume` may be null for a ParaView preset without a range only.
/// Throws core::InputError, also for a presetName with "auto".
PresetLook lookFromOption(const QString& option, const QString& presetName,
                          const core::Volume* volume, const core::Histogram* histogram = nullptr,
                          const core::TransferRangeChoice& rangeChoice = {});

}  // namespace voxscope::ui
