#pragma once

#include <optional>
#include <string>

#include "core/io/slicer_presets.h"
#include "core/scene/render_settings.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/histogram.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"

namespace voxscope::core {

/// --tf, --preset and --tf-range as typed (contracts section 5), whichever front end read them.
struct LookOptions {
    std::string transferFunction;  // empty: the default ramp; "auto": from the histogram; a file
    std::string preset;            // a preset of the --tf file by name; empty: its first
    std::string transferRange;     // empty, "file" or "LO,HI" (data units)
};

/// What a transfer function choice gives one volume: the function, the data-unit range its
/// entries cover, and the lighting and gradient opacity of a preset that has its own.
struct Look {
    TransferFunction function;
    std::optional<SlicerShading> shading;
    std::optional<DataRange> range;  // none: the volume's default range
    /// A Slicer preset's gradient opacity (disabled where it has none); none for the other
    /// kinds, which leave the settings' own.
    std::optional<GradientOpacity> gradientOpacity;
};

/// The refusals that need no volume: a malformed --tf-range, --preset without a file of
/// presets, `--tf-range file` without a file. Throws InputError naming the option.
void checkLookOptions(const LookOptions& options);

/// The look the options ask for, made for `volume`: the ramp when --tf is empty; `auto`, the
/// automatic function of the volume's histogram over the range (`histogram` when it is the
/// histogram over that domain, computed otherwise); a .xml file, the 3D Slicer preset in data
/// units over the volume's default range or LO,HI; any other file, the ParaView preset,
/// stretched onto the range, or with `--tf-range file` over its own x values as data units.
/// `volume` may be null only where none is needed (the ramp, a ParaView preset). Throws
/// InputError.
Look resolveLook(const LookOptions& options, const Volume* volume,
                 const Histogram* histogram = nullptr);

/// The automatic function of the volume's histogram over `domain`; `histogram` is used when it
/// is over that domain, so the loader's copy saves a second pass.
TransferFunction automaticFunctionOver(const Volume& volume, ValueDomain domain,
                                       const Histogram* histogram = nullptr);

/// The raw values a look's function spans in this volume.
ValueDomain lookDomain(const Look& look, const Volume& volume);

/// settings with a preset's lighting: shading on or off as it says, and its Phong material.
RenderSettings withShading(RenderSettings settings, const SlicerShading& shading);
/// settings with what a look brings besides its function: its lighting (withShading) and its
/// gradient opacity, where it has them.
RenderSettings withLook(RenderSettings settings, const Look& look);

}  // namespace voxscope::core
