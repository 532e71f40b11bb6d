#include "ui/transfer/transfer_presets.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "core/base/input_error.h"
#include "core/io/transfer_function_io.h"
#include "core/transfer/auto_transfer.h"
#include "core/volume/value_domain.h"

namespace voxscope::ui {

extern const char kVoxscopePresetsXml[];  // presets/voxscope-presets.xml (embedded_presets.cpp)

namespace {

QString tr(const char* text) { return QCoreApplication::translate("TransferPresets", text); }

std::vector<TransferPreset> fromProperties(std::vector<core::SlicerVolumeProperty> properties,
                                           const QString& origin) {
    std::vector<TransferPreset> presets;
    for (core::SlicerVolumeProperty& property : properties) {
        const QString name = QString::fromStdString(property.name);
        presets.push_back({TransferPreset::Kind::Slicer, name, origin, std::move(property)});
    }
    return presets;
}

bool endsWithXml(const QString& path) { return path.endsWith(".xml", Qt::CaseInsensitive); }

}  // namespace

std::vector<TransferPreset> builtInPresets() {
    std::vector<TransferPreset> presets{
        {TransferPreset::Kind::Automatic, tr("Automatic"), "Voxscope", {}},
        {TransferPreset::Kind::Ramp, tr("Ramp (default)"), "Voxscope", {}},
    };
    // Built into the binary: a parse error here is a bug of the file, which the tests catch.
    for (TransferPreset& preset : fromProperties(
             core::parseSlicerPresets(kVoxscopePresetsXml, "voxscope-presets.xml"), "Voxscope")) {
        presets.push_back(std::move(preset));
    }
    return presets;
}

std::vector<TransferPreset> readPresetFile(const QString& path) {
    return fromProperties(core::readSlicerPresets(path.toStdString()), QFileInfo(path).fileName());
}

core::TransferFunction automaticFunction(const core::Volume& volume,
                                         const core::Histogram* histogram) {
    const core::ValueDomain domain = core::defaultValueDomain(volume);
    if (histogram && histogram->total() > 0 && histogram->domain.low == domain.low &&
        histogram->domain.high == domain.high) {
        return core::automaticTransferFunction(*histogram);  // the loader's, no second pass
    }
    return core::automaticTransferFunction(volume);
}

PresetLook presetLook(const TransferPreset& preset, const core::Volume& volume,
                      const core::Histogram* histogram) {
    switch (preset.kind) {
        case TransferPreset::Kind::Automatic:
            return {automaticFunction(volume, histogram), std::nullopt, std::nullopt, std::nullopt};
        case TransferPreset::Kind::Ramp:
            return {core::TransferFunction(), std::nullopt, std::nullopt, std::nullopt};
        case TransferPreset::Kind::Slicer:
            break;
    }
    return {
        core::sampleSlicerPreset(preset.property, core::defaultValueDomain(volume), volume.units()),
        preset.property.shading, std::nullopt, core::slicerGradientOpacity(preset.property)};
}

core::RenderSettings withShading(core::RenderSettings settings,
                                 const core::SlicerShading& shading) {
    settings.shading = shading.shade;
    settings.phong = {.ambient = float(shading.ambient),
                      .diffuse = float(shading.diffuse),
                      .specular = float(shading.specular),
                      .shininess = float(shading.specularPower)};
    return settings;
}

core::RenderSettings withLook(core::RenderSettings settings, const PresetLook& look) {
    if (look.shading) {
        settings = withShading(settings, *look.shading);
    }
    if (look.gradientOpacity) {
        settings.gradientOpacity = *look.gradientOpacity;
    }
    return settings;
}

PresetLook lookFromOption(const QString& option, const QString& presetName,
                          const core::Volume* volume, const core::Histogram* histogram,
                          const core::TransferRangeChoice& rangeChoice) {
    const bool automatic = option == "auto";
    if (automatic && !presetName.isEmpty()) {
        throw core::InputError(
            "--preset: expected --tf FILE (a file of presets) with it, found --tf auto");
    }
    if (automatic && rangeChoice.fromFile) {
        throw core::InputError(
            "--tf-range: expected --tf FILE with `file` (a preset's own x values), found --tf "
            "auto");
    }
    if ((automatic || endsWithXml(option) || rangeChoice.range) && !volume) {
        throw core::InputError("--tf " + option.toStdString() +
                               ": expected a volume to make it for, found none loaded");
    }
    const std::optional<core::DataRange>& range = rangeChoice.range;
    if (automatic) {
        if (!range) {
            return {automaticFunction(*volume, histogram), std::nullopt, std::nullopt,
                    std::nullopt};
        }
        const core::ValueDomain domain = core::domainForDataRange(*range, volume->units());
        return {core::automaticTransferFunction(core::computeHistogram(*volume, domain)),
                std::nullopt, range, std::nullopt};
    }
    if (endsWithXml(option)) {
        const core::SlicerVolumeProperty preset =
            core::readSlicerPreset(option.toStdString(), presetName.toStdString());
        // Slicer's x values are data units already; `file` and the default both keep them over
        // the volume's range, LO,HI samples them over that range instead.
        if (!range) {
            return presetLook({TransferPreset::Kind::Slicer, {}, {}, preset}, *volume);
        }
        return {core::sampleSlicerPreset(preset, core::domainForDataRange(*range, volume->units()),
                                         volume->units()),
                preset.shading, range, core::slicerGradientOpacity(preset)};
    }
    if (rangeChoice.fromFile) {
        const core::NamedTransferFunction read = core::readTransferFunction(
            option.toStdString(), presetName.toStdString(), core::PresetX::DataUnits);
        return {read.function, std::nullopt, read.fileRange, std::nullopt};
    }
    return {core::readTransferFunction(option.toStdString(), presetName.toStdString()).function,
            std::nullopt, range, std::nullopt};
}

}  // namespace voxscope::ui
