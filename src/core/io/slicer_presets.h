#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/transfer/gradient_opacity.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/patient_space.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

/// One point of a VTK piecewise function: the value y at x.
struct PiecewisePoint {
    double x = 0.0;
    double y = 0.0;
};

/// One point of a VTK colour transfer function: the colour (r, g, b in [0, 1]) at x.
struct ColorPoint {
    double x = 0.0;
    std::array<double, 3> rgb{};
};

/// A preset's lighting, VTK's vtkVolumeProperty attributes as plain numbers. The defaults are
/// vtkVolumeProperty's, for an attribute that a preset leaves out.
struct SlicerShading {
    bool shade = false;
    double ambient = 0.1;
    double diffuse = 0.7;
    double specular = 0.2;
    double specularPower = 10.0;
};

/// What a preset's x values are. Slicer's presets are in data units; Voxscope's own presets for
/// data without physical units (MRI, micro-CT) say voxscopeValues="fraction": x from 0 to 1
/// over the volume's transfer-function domain (entry 0 to entry 255), so one design fits every
/// scanner's range. Slicer ignores the attribute.
enum class PresetValues {
    Data,              // data units (Hounsfield for CT)
    FractionOfDomain,  // 0: the domain's low end, 1: its high end
};

/// One VolumeProperty element of a 3D Slicer presets.xml. Every list is sorted by x, and of
/// points at the same x only the last in the file is kept (vtkPiecewiseFunction::AddPoint
/// replaces a point at the same x).
struct SlicerVolumeProperty {
    std::string name;
    std::vector<PiecewisePoint> scalarOpacity;  // x: data units (Hounsfield for CT); y in [0, 1]
    std::vector<ColorPoint> colorTransfer;      // x: data units
    /// x: gradient magnitude in data units per mm, y: opacity factor in [0, 1]; applied through
    /// slicerGradientOpacity. Empty where the preset has none.
    std::vector<PiecewisePoint> gradientOpacity;
    SlicerShading shading;
    PresetValues values = PresetValues::Data;
};

/// Reads the VolumeProperty elements of a 3D Slicer presets.xml (Slicer's own file has them
/// under <MRML>; any root element is accepted). Each list attribute is "N x1 v1 x2 v2 ...", N
/// counting the numbers after it (not the points): scalarOpacity and gradientOpacity have
/// pairs (x, y), colorTransfer quadruples (x, r, g, b). scalarOpacity and colorTransfer are
/// required, gradientOpacity and the shading attributes are optional; other attributes are
/// ignored, but for voxscopeValues ("data", the default, or "fraction"). Refused, with an
/// InputError naming the source, the line and the problem: XML that does not parse, a DOCTYPE
/// (entities are never needed), no VolumeProperty, a missing name, a count that does not match the
/// numbers, a value that is not a finite number or lies outside [0, 1] where it must be an opacity
/// or colour.
std::vector<SlicerVolumeProperty> parseSlicerPresets(std::string_view xml,
                                                     std::string_view sourceName);
std::vector<SlicerVolumeProperty> readSlicerPresets(const std::filesystem::path& path);

/// The preset named presetName, or the first when presetName is empty. An unknown name throws
/// an InputError that names the source and lists the names it holds.
const SlicerVolumeProperty& selectSlicerPreset(const std::vector<SlicerVolumeProperty>& presets,
                                               std::string_view presetName,
                                               std::string_view sourceName);
/// The preset's gradient opacity (core::GradientOpacity::fromPoints, enabled), or the disabled
/// default where the preset has no gradientOpacity list. Its x values are data units per mm
/// whatever the preset's PresetValues.
GradientOpacity slicerGradientOpacity(const SlicerVolumeProperty& preset);

/// readSlicerPresets then selectSlicerPreset.
SlicerVolumeProperty readSlicerPreset(const std::filesystem::path& path,
                                      std::string_view presetName);

/// The preset's 256 entries over a volume's domain of raw stored values: entry i sits at the raw
/// value of domain entry position i, which `units` turns into the data value where the
/// preset's functions are sampled (piecewise linear between points, the end values outside
/// them, as VTK's functions are); a PresetValues::FractionOfDomain preset is sampled at i / 255
/// instead. Opacity is used as it stands: per voxel here, per ScalarOpacityUnitDistance (1 mm
/// unless set) in VTK, the same for 1 mm voxels.
TransferFunction sampleSlicerPreset(const SlicerVolumeProperty& preset, ValueDomain domain,
                                    const DataUnits& units);

}  // namespace voxscope::core
