#include "core/io/transfer_look.h"

#include <algorithm>
#include <cctype>

#include "core/base/input_error.h"
#include "core/io/transfer_function_io.h"
#include "core/transfer/auto_transfer.h"

namespace voxscope::core {

namespace {

bool isSlicerPresetFile(const std::string& file) {
    std::string lower = file;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".xml") == 0;
}

// What stands in for a file of presets, as the refusals name it.
std::string withoutFile(const std::string& transferFunction) {
    return transferFunction.empty() ? "no --tf" : "--tf auto";
}

Look slicerLook(const LookOptions& options, const std::optional<DataRange>& range,
                const Volume& volume) {
    const SlicerVolumeProperty preset = readSlicerPreset(options.transferFunction, options.preset);
    // Slicer's x values are data units already: `file` and the default both sample them over
    // the volume's range, LO,HI over that range.
    const ValueDomain domain =
        range ? domainForDataRange(*range, volume.units()) : defaultValueDomain(volume);
    return {sampleSlicerPreset(preset, domain, volume.units()), preset.shading, range,
            slicerGradientOpacity(preset)};
}

}  // namespace

void checkLookOptions(const LookOptions& options) {
    const TransferRangeChoice choice = parseTransferRange(options.transferRange);
    const std::string& file = options.transferFunction;
    const bool noFile = file.empty() || file == "auto";
    if (noFile && !options.preset.empty()) {
        throw InputError("--preset: expected --tf FILE (a file of presets) with it, found " +
                         withoutFile(file));
    }
    if (noFile && choice.fromFile) {
        throw InputError(
            "--tf-range: expected --tf FILE with `file` (a preset's own x values), found " +
            withoutFile(file));
    }
}

Look resolveLook(const LookOptions& options, const Volume* volume, const Histogram* histogram) {
    checkLookOptions(options);
    const TransferRangeChoice choice = parseTransferRange(options.transferRange);
    const std::string& file = options.transferFunction;
    const bool automatic = file == "auto";
    if ((automatic || isSlicerPresetFile(file)) && !volume) {
        throw InputError("--tf " + file + ": expected a volume to make it for, found none loaded");
    }
    if (file.empty()) {
        return {TransferFunction(), std::nullopt, choice.range, std::nullopt};
    }
    if (automatic) {
        const ValueDomain domain = choice.range ? domainForDataRange(*choice.range, volume->units())
                                                : defaultValueDomain(*volume);
        return {automaticFunctionOver(*volume, domain, histogram), std::nullopt, choice.range,
                std::nullopt};
    }
    if (isSlicerPresetFile(file)) {
        return slicerLook(options, choice.range, *volume);
    }
    if (choice.fromFile) {
        const NamedTransferFunction read =
            readTransferFunction(file, options.preset, PresetX::DataUnits);
        return {read.function, std::nullopt, read.fileRange, std::nullopt};
    }
    return {readTransferFunction(file, options.preset).function, std::nullopt, choice.range,
            std::nullopt};
}

TransferFunction automaticFunctionOver(const Volume& volume, ValueDomain domain,
                                       const Histogram* histogram) {
    if (histogram && histogram->total() > 0 && histogram->domain.low == domain.low &&
        histogram->domain.high == domain.high) {
        return automaticTransferFunction(*histogram);
    }
    return automaticTransferFunction(computeHistogram(volume, domain));
}

ValueDomain lookDomain(const Look& look, const Volume& volume) {
    return look.range ? domainForDataRange(*look.range, volume.units())
                      : defaultValueDomain(volume);
}

RenderSettings withShading(RenderSettings settings, const SlicerShading& shading) {
    settings.shading = shading.shade;
    settings.phong = {.ambient = float(shading.ambient),
                      .diffuse = float(shading.diffuse),
                      .specular = float(shading.specular),
                      .shininess = float(shading.specularPower)};
    return settings;
}

RenderSettings withLook(RenderSettings settings, const Look& look) {
    if (look.shading) {
        settings = withShading(settings, *look.shading);
    }
    if (look.gradientOpacity) {
        settings.gradientOpacity = *look.gradientOpacity;
    }
    return settings;
}

}  // namespace voxscope::core
