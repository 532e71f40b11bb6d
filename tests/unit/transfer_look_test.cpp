// The one resolver of --tf, --preset and --tf-range (core/io/transfer_look.h) that `voxscope
// render`, `bench`, `slice` and the application all use.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/base/input_error.h"
#include "core/io/transfer_look.h"
#include "core/transfer/auto_transfer.h"
#include "core/volume/histogram.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using test::ScratchDir;

// 4x4x4 CT voxels: half of them air at -1024 HU, half 1000 HU (stored: HU + 1024).
Volume twoTissues() {
    Volume volume({4, 4, 4}, glm::vec3(1.0f), VoxelType::UInt16);
    std::span<std::uint16_t> voxels = volume.voxels16();
    for (std::size_t i = 0; i < voxels.size(); ++i) {
        voxels[i] = std::uint16_t(i < voxels.size() / 2 ? 0 : 2024);
    }
    volume.updateValueRange();
    volume.setUnits({.offset = -1024.0, .scale = 1.0});
    return volume;
}

std::string refusal(const LookOptions& options, const Volume* volume) {
    try {
        resolveLook(options, volume);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

constexpr std::string_view kTwoPresets = R"(<MRML>
  <VolumeProperty name="first" scalarOpacity="4 -1024 0 3071 1" colorTransfer="4 0 1 1 1"/>
  <VolumeProperty name="second" shade="1" ambient="0.4"
      scalarOpacity="4 -1024 0.5 3071 0.5" colorTransfer="4 0 0 1 0"/>
</MRML>)";

TEST(TransferLook, NoTfIsTheRampOverTheGivenRange) {
    const Volume volume = twoTissues();
    const Look look = resolveLook({"", "", "-1000,1000"}, &volume);
    EXPECT_EQ(look.function, TransferFunction());
    ASSERT_TRUE(look.range);
    EXPECT_EQ(*look.range, (DataRange{-1000.0, 1000.0}));
    // Stored values are HU + 1024: the range's ends are 24 and 2024.
    EXPECT_FLOAT_EQ(lookDomain(look, volume).low, 24.0f);
    EXPECT_FLOAT_EQ(lookDomain(look, volume).high, 2024.0f);
    EXPECT_FALSE(look.shading);
    EXPECT_FALSE(look.gradientOpacity);
}

TEST(TransferLook, AutoIsTheAutomaticFunctionAndReusesAHistogramOverItsDomain) {
    const Volume volume = twoTissues();
    const TransferFunction expected = automaticTransferFunction(volume);
    EXPECT_EQ(resolveLook({"auto", "", ""}, &volume).function, expected);
    // A histogram over the volume's default domain stands in for the volume's voxels: this one
    // (all voxels in the low bin) makes a different function, so it must have been used.
    Histogram lowOnly = computeHistogram(volume, defaultValueDomain(volume));
    std::fill(lowOnly.counts.begin(), lowOnly.counts.end(), 0);
    lowOnly.counts.front() = 64;
    const TransferFunction fromLowOnly = automaticTransferFunction(lowOnly);
    ASSERT_NE(fromLowOnly, expected);
    EXPECT_EQ(resolveLook({"auto", "", ""}, &volume, &lowOnly).function, fromLowOnly);
    // Over another range that histogram does not apply.
    EXPECT_EQ(resolveLook({"auto", "", "-1000,1000"}, &volume, &lowOnly).function,
              automaticTransferFunction(
                  computeHistogram(volume, domainForDataRange({-1000.0, 1000.0}, volume.units()))));
}

TEST(TransferLook, ASlicerPresetByNameWithItsLighting) {
    ScratchDir dir;
    const std::string path = dir.write("two.xml", kTwoPresets).string();
    const Volume volume = twoTissues();
    const Look second = resolveLook({path, "second", ""}, &volume);
    EXPECT_EQ(second.function.entry(7), glm::vec4(0.0f, 1.0f, 0.0f, 0.5f));
    ASSERT_TRUE(second.shading);
    EXPECT_EQ(second.shading->ambient, 0.4);
    EXPECT_TRUE(second.shading->shade);
    ASSERT_TRUE(second.gradientOpacity);
    EXPECT_FALSE(second.range);  // data units over the volume's own range
    // Without a name, the first: opacity 0 at -1024 HU, the volume's lowest value.
    EXPECT_EQ(resolveLook({path, "", ""}, &volume).function.entry(0).a, 0.0f);

    const RenderSettings lit = withLook(RenderSettings{}, second);
    EXPECT_TRUE(lit.shading);
    EXPECT_FLOAT_EQ(lit.phong.ambient, 0.4f);
    EXPECT_FLOAT_EQ(lit.phong.diffuse, 0.7f);  // vtkVolumeProperty's default, as Slicer's
    EXPECT_NE(refusal({path, "third", ""}, &volume).find("first, second"), std::string::npos);
}

TEST(TransferLook, AParaViewPresetOverItsOwnXValues) {
    ScratchDir dir;
    const std::string path = dir.write("hu.json", R"([{"Name": "hu",
        "RGBPoints": [-1000, 0, 0, 1,   3000, 1, 0, 0],
        "Points": [-1000, 1, 0.5, 0,   3000, 1, 0.5, 0]}])")
                                 .string();
    const Volume volume = twoTissues();
    const Look own = resolveLook({path, "", "file"}, &volume);
    ASSERT_TRUE(own.range);
    EXPECT_EQ(*own.range, (DataRange{-1000.0, 3000.0}));
    // 1000 HU is half way along [-1000, 3000] HU.
    const glm::vec4 at1000 = own.function.classify(2024.0f, lookDomain(own, volume));
    EXPECT_NEAR(at1000.r, 0.5f, 1e-5f);
    EXPECT_NEAR(at1000.b, 0.5f, 1e-5f);
    // Without `file`, stretched onto the volume's [-1024, 1000] HU: 1000 HU is the last point.
    const Look stretched = resolveLook({path, "", ""}, &volume);
    EXPECT_FALSE(stretched.range);
    EXPECT_EQ(stretched.function.classify(2024.0f, lookDomain(stretched, volume)),
              glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    // A ParaView preset needs no volume.
    EXPECT_EQ(resolveLook({path, "", ""}, nullptr).function, stretched.function);
}

TEST(TransferLook, RefusalsSayWhatIsMissing) {
    const Volume volume = twoTissues();
    EXPECT_EQ(refusal({"", "CT bone", ""}, &volume),
              "--preset: expected --tf FILE (a file of presets) with it, found no --tf");
    EXPECT_EQ(refusal({"auto", "CT bone", ""}, &volume),
              "--preset: expected --tf FILE (a file of presets) with it, found --tf auto");
    EXPECT_EQ(refusal({"auto", "", "file"}, &volume),
              "--tf-range: expected --tf FILE with `file` (a preset's own x values), found --tf "
              "auto");
    EXPECT_EQ(refusal({"auto", "", ""}, nullptr),
              "--tf auto: expected a volume to make it for, found none loaded");
    // Checked before any volume is read.
    EXPECT_THROW(checkLookOptions({"", "", "file"}), InputError);
    EXPECT_THROW(checkLookOptions({"", "", "9,1"}), InputError);
    EXPECT_NO_THROW(checkLookOptions({"x.json", "name", "file"}));
}

}  // namespace
}  // namespace voxscope::core
