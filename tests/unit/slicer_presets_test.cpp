#include "core/io/slicer_presets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using voxscope::test::ScratchDir;

// Two entries of 3D Slicer's Modules/Loadable/VolumeRendering/Resources/presets.xml, as the file
// writes them (attributes in its order, under <MRML>).
constexpr std::string_view kSlicerPresets = R"(<?xml version="1.0" encoding="utf-8"?>
<MRML>
  <VolumeProperty selected="false" hideFromEditors="false" name="CT-Bone" gradientOpacity="4 0 1 255 1" userTags="" specularPower="10" scalarOpacity="8 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882" id="vtkMRMLVolumePropertyNode3" specular="0.2" shade="1" ambient="0.1" colorTransfer="16 -3024 0 0 0 -16.4458 0.729412 0.254902 0.301961 641.385 0.905882 0.815686 0.552941 3071 1 1 1" selectable="true" diffuse="0.9" interpolation="1"/>
  <VolumeProperty selected="false" hideFromEditors="false" name="MR-Default" gradientOpacity="4 0 1 255 1" userTags="" specularPower="1" scalarOpacity="12 0 0 20 0 40 0.15 120 0.3 220 0.375 1024 0.5" id="vtkMRMLVolumePropertyNode22" specular="0" shade="1" ambient="0.2" colorTransfer="24 0 0 0 0 20 0.168627 0 0 40 0.403922 0.145098 0.0784314 120 0.780392 0.607843 0.380392 220 0.847059 0.835294 0.788235 1024 1 1 1" selectable="true" diffuse="1" interpolation="1"/>
</MRML>
)";

// One VolumeProperty with the given list attributes (and no shading attributes).
std::string onePreset(std::string_view scalarOpacity, std::string_view colorTransfer,
                      std::string_view extra = {}) {
    std::string xml = "<VolumeProperties>\n  <VolumeProperty name=\"test\" scalarOpacity=\"";
    xml.append(scalarOpacity).append("\" colorTransfer=\"").append(colorTransfer);
    xml.append("\" ").append(extra).append("/>\n</VolumeProperties>\n");
    return xml;
}

// The message parseSlicerPresets gives for this text; fails the test if it is accepted.
std::string refusal(std::string_view xml) {
    try {
        parseSlicerPresets(xml, "presets.xml");
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("presets.xml"));
        EXPECT_THAT(e.what(), HasSubstr("expected"));
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << xml;
    return {};
}

TEST(SlicerPresets, ReadsSlicersOwnEntries) {
    const auto presets = parseSlicerPresets(kSlicerPresets, "presets.xml");
    ASSERT_EQ(presets.size(), 2u);
    const SlicerVolumeProperty& bone = presets[0];
    EXPECT_EQ(bone.name, "CT-Bone");
    // "8 ..." is 8 numbers, 4 points of (x, opacity).
    ASSERT_EQ(bone.scalarOpacity.size(), 4u);
    EXPECT_EQ(bone.scalarOpacity[0].x, -3024.0);
    EXPECT_EQ(bone.scalarOpacity[0].y, 0.0);
    EXPECT_EQ(bone.scalarOpacity[2].x, 641.385);
    EXPECT_EQ(bone.scalarOpacity[2].y, 0.715686);
    // "16 ..." is 4 points of (x, r, g, b).
    ASSERT_EQ(bone.colorTransfer.size(), 4u);
    EXPECT_EQ(bone.colorTransfer[1].x, -16.4458);
    EXPECT_EQ(bone.colorTransfer[1].rgb[0], 0.729412);
    EXPECT_EQ(bone.colorTransfer[1].rgb[2], 0.301961);
    EXPECT_EQ(bone.colorTransfer[3].rgb[1], 1.0);
    ASSERT_EQ(bone.gradientOpacity.size(), 2u);
    EXPECT_EQ(bone.gradientOpacity[1].x, 255.0);
    EXPECT_EQ(bone.gradientOpacity[1].y, 1.0);
    EXPECT_TRUE(bone.shading.shade);
    EXPECT_EQ(bone.shading.ambient, 0.1);
    EXPECT_EQ(bone.shading.diffuse, 0.9);
    EXPECT_EQ(bone.shading.specular, 0.2);
    EXPECT_EQ(bone.shading.specularPower, 10.0);

    const SlicerVolumeProperty& mr = presets[1];
    EXPECT_EQ(mr.name, "MR-Default");
    EXPECT_EQ(mr.scalarOpacity.size(), 6u);
    EXPECT_EQ(mr.colorTransfer.size(), 6u);
    EXPECT_EQ(mr.shading.ambient, 0.2);
    EXPECT_EQ(mr.shading.specular, 0.0);
    EXPECT_EQ(mr.shading.specularPower, 1.0);
}

TEST(SlicerPresets, SelectsByNameOrTheFirst) {
    const auto presets = parseSlicerPresets(kSlicerPresets, "presets.xml");
    EXPECT_EQ(selectSlicerPreset(presets, "MR-Default", "presets.xml").name, "MR-Default");
    EXPECT_EQ(selectSlicerPreset(presets, "", "presets.xml").name, "CT-Bone");
}

TEST(SlicerPresets, AnUnknownNameListsTheNamesThereAre) {
    const auto presets = parseSlicerPresets(kSlicerPresets, "presets.xml");
    try {
        selectSlicerPreset(presets, "CT-Lung", "presets.xml");
        FAIL() << "an unknown preset was accepted";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("presets.xml"));
        EXPECT_THAT(e.what(), HasSubstr("'CT-Lung'"));
        EXPECT_THAT(e.what(), HasSubstr("CT-Bone, MR-Default"));
    }
}

TEST(SlicerPresets, SamplesInDataUnitsThroughTheVolumesUnits) {
    // Opacity 0 at data value 0 up to 1 at 100; red 0 to 1 and green 0 to 0.5 over the same.
    const auto presets =
        parseSlicerPresets(onePreset("4 0 0 100 1", "8 0 0 0 0 100 1 0.5 0"), "presets.xml");
    // 8-bit domain (entry i is stored value i) with data = stored - 100: entry 100 is data 0,
    // entry 150 data 50, entry 200 data 100.
    const TransferFunction shifted =
        sampleSlicerPreset(presets[0], {0.0f, 255.0f}, DataUnits{-100.0, 1.0});
    EXPECT_FLOAT_EQ(shifted.entry(100).a, 0.0f);
    EXPECT_FLOAT_EQ(shifted.entry(150).a, 0.5f);
    EXPECT_FLOAT_EQ(shifted.entry(150).r, 0.5f);
    EXPECT_FLOAT_EQ(shifted.entry(150).g, 0.25f);
    EXPECT_FLOAT_EQ(shifted.entry(200).a, 1.0f);
    // Outside the points the end values hold, as in VTK's functions.
    EXPECT_FLOAT_EQ(shifted.entry(0).a, 0.0f);
    EXPECT_FLOAT_EQ(shifted.entry(255).a, 1.0f);
    EXPECT_FLOAT_EQ(shifted.entry(255).g, 0.5f);

    // A 16-bit domain [1000, 1510] (entry i is stored 1000 + 2 i) with data = 0.5 * stored - 500:
    // entry 25 is stored 1050, data 25, so opacity 0.25.
    const TransferFunction scaled =
        sampleSlicerPreset(presets[0], {1000.0f, 1510.0f}, DataUnits{-500.0, 0.5});
    EXPECT_FLOAT_EQ(scaled.entry(0).a, 0.0f);
    EXPECT_FLOAT_EQ(scaled.entry(25).a, 0.25f);
    EXPECT_FLOAT_EQ(scaled.entry(100).a, 1.0f);
}

TEST(SlicerPresets, CtBoneOnHounsfieldUnitsHidesAirAndShowsBone) {
    const auto presets = parseSlicerPresets(kSlicerPresets, "presets.xml");
    // Stored 0..4095 with Hounsfield = stored - 1024, as many CT files are.
    const ValueDomain domain{0.0f, 4095.0f};
    const DataUnits hounsfield{-1024.0, 1.0};
    const TransferFunction bone = sampleSlicerPreset(presets[0], domain, hounsfield);
    for (int i = 0; i < kTransferEntryCount; ++i) {
        const double hu = hounsfield.value(domain.low + (domain.high - domain.low) * i / 255.0);
        if (hu <= -16.4458) {  // air, fat and water: the preset's opacity is 0 up to there
            EXPECT_EQ(bone.entry(i).a, 0.0f) << hu;
        }
        if (hu >= 641.385) {  // bone: between the preset's 0.715686 and 0.705882
            EXPECT_NEAR(bone.entry(i).a, 0.71f, 0.006f) << hu;
        }
    }
}

TEST(SlicerPresets, OfPointsAtOneXTheLastStaysAsInVtk) {
    const auto presets =
        parseSlicerPresets(onePreset("6 0 0 50 0.2 50 0.8", "8 0 1 1 1 100 1 1 1"), "presets.xml");
    ASSERT_EQ(presets[0].scalarOpacity.size(), 2u);
    EXPECT_EQ(presets[0].scalarOpacity[1].y, 0.8);
    const TransferFunction function = sampleSlicerPreset(presets[0], {0.0f, 255.0f}, DataUnits{});
    EXPECT_FLOAT_EQ(function.entry(25).a, 0.4f);
}

// voxscopeValues="fraction" (Voxscope's presets for data without units): x runs from 0 at the
// domain's first entry to 1 at its last, whatever the values and units; "data" is the default.
TEST(SlicerPresets, FractionPresetsSpanTheDomainWhateverItsUnits) {
    const auto presets = parseSlicerPresets(
        onePreset("4 0 0 1 1", "8 0 0 0 0 1 1 0.5 0", "voxscopeValues=\"fraction\""), "p.xml");
    EXPECT_EQ(presets[0].values, PresetValues::FractionOfDomain);
    const TransferFunction function =
        sampleSlicerPreset(presets[0], {1000.0f, 3000.0f}, DataUnits{-1024.0, 1.0});
    EXPECT_FLOAT_EQ(function.entry(0).a, 0.0f);
    EXPECT_FLOAT_EQ(function.entry(255).a, 1.0f);
    EXPECT_FLOAT_EQ(function.entry(255).g, 0.5f);
    EXPECT_NEAR(function.entry(51).a, 0.2f, 1e-6f);  // 51 / 255
    EXPECT_EQ(
        parseSlicerPresets(onePreset("2 0 0", "4 0 0 0 0", "voxscopeValues=\"data\""), "p.xml")[0]
            .values,
        PresetValues::Data);
    EXPECT_THAT(refusal(onePreset("2 0 0", "4 0 0 0 0", "voxscopeValues=\"percent\"")),
                HasSubstr("data or fraction"));
}

TEST(SlicerPresets, ShadingAttributesDefaultToVtks) {
    const auto presets = parseSlicerPresets(onePreset("2 0 1", "4 0 1 1 1"), "presets.xml");
    const SlicerShading vtk;
    EXPECT_FALSE(presets[0].shading.shade);
    EXPECT_EQ(presets[0].shading.ambient, vtk.ambient);
    EXPECT_EQ(presets[0].shading.specularPower, vtk.specularPower);
    EXPECT_TRUE(presets[0].gradientOpacity.empty());
}

TEST(SlicerPresets, ACountThatDoesNotMatchItsNumbersIsRefused) {
    // N counts the numbers after it, not the points: "2 0 0 100 1" claims 2 and has 4.
    const std::string message = refusal(onePreset("2 0 0 100 1", "4 0 1 1 1"));
    EXPECT_THAT(message, HasSubstr("scalarOpacity"));
    EXPECT_THAT(message, HasSubstr("N = 2 followed by 4 numbers"));
    EXPECT_THAT(message, HasSubstr("line 2"));
    EXPECT_THAT(refusal(onePreset("4 0 0 100 1", "8 0 1 1 1 100 1 1")), HasSubstr("colorTransfer"));
    EXPECT_THAT(refusal(onePreset("2 0 1", "4 0 1 1 1", "gradientOpacity=\"4 0 1\"")),
                HasSubstr("gradientOpacity"));
}

TEST(SlicerPresets, BadListsAreRefused) {
    // A count that matches but leaves half a point.
    EXPECT_THAT(refusal(onePreset("3 0 0 100", "4 0 1 1 1")), HasSubstr("found 3 numbers"));
    EXPECT_THAT(refusal(onePreset("0", "4 0 1 1 1")), HasSubstr("at least one point"));
    EXPECT_THAT(refusal(onePreset("", "4 0 1 1 1")), HasSubstr("a count"));
    EXPECT_THAT(refusal(onePreset("4 0 0 100 1.5", "4 0 1 1 1")), HasSubstr("[0, 1]"));
    EXPECT_THAT(refusal(onePreset("4 0 0 100 1", "4 0 1 -1 1")), HasSubstr("[0, 1]"));
    EXPECT_THAT(refusal(onePreset("4 0 0 100 one", "4 0 1 1 1")), HasSubstr("'one'"));
    EXPECT_THAT(refusal(onePreset("4 0 0 nan 1", "4 0 1 1 1")), HasSubstr("finite"));
    EXPECT_THAT(refusal(onePreset("4 0 0 1e999 1", "4 0 1 1 1")), HasSubstr("finite"));
    EXPECT_THAT(refusal(onePreset("2 0 1", "4 0 1 1 1", "shade=\"2\"")), HasSubstr("shade"));
    EXPECT_THAT(refusal(onePreset("2 0 1", "4 0 1 1 1", "ambient=\"x\"")), HasSubstr("ambient"));
}

TEST(SlicerPresets, FilesThatAreNotPresetsAreRefused) {
    EXPECT_THAT(refusal("[{\"Name\": \"a ParaView preset\"}]"), HasSubstr("well-formed XML"));
    EXPECT_THAT(refusal("<MRML><VolumeProperty name=\"a\"></MRML>"), HasSubstr("line 1"));
    EXPECT_THAT(refusal("<MRML></MRML>"), HasSubstr("VolumeProperty elements"));
    EXPECT_THAT(refusal("<MRML><VolumeProperty scalarOpacity=\"2 0 1\"/></MRML>"),
                HasSubstr("name"));
    EXPECT_THAT(refusal("<MRML><VolumeProperty name=\"a\" scalarOpacity=\"2 0 1\"/></MRML>"),
                HasSubstr("colorTransfer attribute"));
    // No DTD: a preset never needs entities, and refusing them keeps their expansion out.
    EXPECT_THAT(refusal("<?xml version=\"1.0\"?>\n<!DOCTYPE MRML [<!ENTITY a \"aaaa\">]>\n"
                        "<MRML>&a;</MRML>"),
                HasSubstr("DOCTYPE"));
}

TEST(SlicerPresets, ReadsAFileAndNamesItInErrors) {
    ScratchDir dir;
    const auto path = dir.write("presets.xml", std::string(kSlicerPresets));
    EXPECT_EQ(readSlicerPreset(path, "MR-Default").name, "MR-Default");
    try {
        readSlicerPreset(dir.file("missing.xml"), "");
        FAIL() << "a missing file was accepted";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("missing.xml"));
    }
}

}  // namespace
}  // namespace voxscope::core
