#pragma once

#include <QString>
#include <vector>

#include "core/io/slicer_presets.h"
#include "core/io/transfer_look.h"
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
/// lighting of a preset that has its own (core::withLook applies it to the settings).
using PresetLook = core::Look;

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

}  // namespace voxscope::ui
