#include "ui/transfer/transfer_presets.h"

#include <QCoreApplication>
#include <QFileInfo>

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
    return core::automaticFunctionOver(volume, core::defaultValueDomain(volume), histogram);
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

}  // namespace voxscope::ui
