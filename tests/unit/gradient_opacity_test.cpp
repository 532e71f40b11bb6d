// Gradient opacity: the model (a table of factors over |grad v| in data units per mm), and its
// effect in the CPU reference and the fast caster, on a ramp whose slope is known by hand.
#include "core/transfer/gradient_opacity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/cpu/fast/fast_ray_caster.h"
#include "core/cpu/ray_queries.h"
#include "core/io/slicer_presets.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/phantom.h"
#include "gradient_ramp.h"
#include "image_compare.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::constantFunction;
using voxscope::test::headOn;
using voxscope::test::psnr;
using voxscope::test::unshaded;

using voxscope::test::gradientRampVolume;
using voxscope::test::gradientStepAt;
using voxscope::test::kRampSlopePerMm;

const glm::vec4 kColour{0.8f, 0.5f, 0.25f, 0.2f};

Image render(const Volume& volume, const RenderSettings& settings, int size = 9) {
    const TransferFunction function = constantFunction(kColour);
    const BrickGrid bricks(volume);
    VolumeScene scene{volume, function, defaultValueDomain(volume)};
    scene.bricks = &bricks;
    return renderCpu(scene, headOn(), settings, size, size);
}

RenderSettings withGradientOpacity(RenderSettings settings, const GradientOpacity& function) {
    settings.gradientOpacity = function;
    return settings;
}

TEST(GradientOpacity, DisabledByDefaultWithFactorOneEverywhere) {
    const GradientOpacity function;
    EXPECT_FALSE(function.enabled());
    EXPECT_EQ(function.factor(0.0f), 1.0f);
    EXPECT_EQ(function.factor(1e6f), 1.0f);
}

TEST(GradientOpacity, FromPointsIsPiecewiseLinearAndClampedAtTheEnds) {
    // Unsorted on purpose; the table spans [0, 255], the last x, so entry i sits at i.
    const GradientOpacity function =
        GradientOpacity::fromPoints({{255.0, 1.0}, {51.0, 0.0}, {153.0, 1.0}});
    EXPECT_TRUE(function.enabled());
    EXPECT_EQ(function.maxMagnitude(), 255.0f);
    EXPECT_EQ(function.factor(0.0f), 0.0f);  // before the first point: its value
    EXPECT_EQ(function.factor(51.0f), 0.0f);
    EXPECT_NEAR(function.factor(102.0f), 0.5f, 1e-6f);  // half way from 51 to 153
    EXPECT_NEAR(function.factor(76.5f), 0.25f, 1e-6f);  // between entries 76 and 77
    EXPECT_EQ(function.factor(200.0f), 1.0f);
    EXPECT_EQ(function.factor(1000.0f), 1.0f);  // beyond the table: its last entry
}

TEST(GradientOpacity, FactorsAreClampedAndTheStrokeLeavesNoGaps) {
    GradientOpacity function = GradientOpacity::fromPoints({{0.0, 2.0}, {10.0, -1.0}});
    EXPECT_EQ(function.factors().front(), 1.0f);
    EXPECT_EQ(function.factors().back(), 0.0f);
    function.drawLine(200, 0.0f, 100, 1.0f);  // right to left
    EXPECT_EQ(function.factors()[100], 1.0f);
    EXPECT_NEAR(function.factors()[150], 0.5f, 1e-6f);
    EXPECT_EQ(function.factors()[200], 0.0f);
}

TEST(GradientOpacity, RendererGradientsBecomeDataUnitsPerMillimetre) {
    // Domain [0, 255] stored units, 0.5 data units per stored unit, smallest spacing 0.25 mm:
    // a renderer length of 1 (the whole domain per smallest voxel) is 127.5 / 0.25 = 510 / mm.
    EXPECT_FLOAT_EQ(dataGradientPerRendererGradient({0.0f, 255.0f}, 0.5, 0.25f), 510.0f);
    const Volume volume = gradientRampVolume({-1024.0, 2.0});
    EXPECT_FLOAT_EQ(dataGradientPerRendererGradient(volume, {0.0f, 255.0f}), 510.0f);  // 1 mm
}

TEST(GradientOpacity, TheRampsMagnitudesAreItsSlope) {
    // Encoded in 8 bits (square root): within 3 % of the slope. The interior voxels (30 of 32
    // columns) hold the slope, the two end columns half of it.
    const Volume volume = gradientRampVolume();
    const GradientVolume gradients(volume);
    EXPECT_NEAR(largestGradientMagnitude(gradients, volume), kRampSlopePerMm, 0.12f);
    const std::vector<double> counts =
        gradientMagnitudeHistogram(gradients, volume, 2 * kRampSlopePerMm, 8);
    ASSERT_EQ(counts.size(), 8u);
    // Bins of 1 unit per mm. Byte 32 (3.78 to 4.03 per mm) holds the slope: bins 3 and 4; byte
    // 23 (1.93 to 2.10) the half slope: bins 1 and 2; nothing anywhere else.
    EXPECT_NEAR(counts[3] + counts[4], 30.0 * 16 * 8, 1e-6);
    EXPECT_NEAR(counts[1] + counts[2], 2.0 * 16 * 8, 1e-6);
    EXPECT_EQ(counts[0] + counts[5] + counts[6] + counts[7], 0.0);
}

TEST(GradientOpacity, AStepBelowTheRampsSlopeChangesNothing) {
    for (const Gradients source : {Gradients::OnTheFly, Gradients::Precomputed}) {
        for (const bool shading : {false, true}) {
            RenderSettings settings;
            settings.shading = shading;
            settings.gradients = source;
            const Image ungated = render(gradientRampVolume(), settings);
            const Image gated =
                render(gradientRampVolume(),
                       withGradientOpacity(settings, gradientStepAt(kRampSlopePerMm / 8)));
            EXPECT_EQ(gated.pixels, ungated.pixels) << "shading " << shading;
            EXPECT_GT(ungated.at(4, 4).a, 0.5f);  // the ramp is there to be seen
        }
    }
}

TEST(GradientOpacity, AStepAboveTheRampsSlopeMakesItTransparent) {
    for (const Gradients source : {Gradients::OnTheFly, Gradients::Precomputed}) {
        RenderSettings settings;
        settings.gradients = source;
        settings.background = {0.1f, 0.2f, 0.3f};
        const Image gated =
            render(gradientRampVolume(),
                   withGradientOpacity(settings, gradientStepAt(2 * kRampSlopePerMm)));
        for (const glm::vec4& pixel : gated.pixels) {
            EXPECT_EQ(pixel, glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));
        }
    }
}

TEST(GradientOpacity, TheUnitsScaleIsPartOfTheSlope) {
    // A step at 6 units per mm: above the slope of 4 for plain values, below the slope of 8 for
    // values rescaled by 2 (a CT's RescaleSlope), so the same voxels show.
    const RenderSettings settings = withGradientOpacity(unshaded(), gradientStepAt(6.0));
    EXPECT_EQ(render(gradientRampVolume(), settings).at(4, 4).a, 0.0f);
    EXPECT_GT(render(gradientRampVolume({-1024.0, 2.0}), settings).at(4, 4).a, 0.5f);
}

TEST(GradientOpacity, HalfAFactorGivesTheClosedFormOpacityHeadOn) {
    // Factor 0 at 0 to 1 at 8 per mm: 0.5 at the slope 4. Each centre ray crosses 8 voxels of
    // the smallest spacing, so its opacity is 1 - (1 - 0.5 a)^8 whatever the step.
    RenderSettings settings =
        withGradientOpacity(unshaded(), GradientOpacity::fromPoints({{0.0, 0.0}, {8.0, 1.0}}));
    settings.gradients = Gradients::OnTheFly;  // exact central differences of the linear ramp
    const float expected = 1.0f - std::pow(1.0f - 0.5f * kColour.a, 8.0f);  // 0.5695
    for (const float step : {0.25f, 0.5f, 1.0f}) {
        settings.stepVoxels = step;
        const glm::vec4 centre = render(gradientRampVolume(), settings).at(4, 4);
        EXPECT_NEAR(centre.a, expected, 1e-4f) << "step " << step;
        EXPECT_NEAR(centre.r, kColour.r * expected, 1e-4f);
    }
}

TEST(GradientOpacity, BothCompositingOrdersAgree) {
    RenderSettings settings = withGradientOpacity(
        RenderSettings(), GradientOpacity::fromPoints({{0.0, 0.0}, {8.0, 1.0}}));
    const Image frontToBack = render(gradientRampVolume(), settings, 24);
    settings.compositing = Compositing::BackToFront;
    const Image backToFront = render(gradientRampVolume(), settings, 24);
    EXPECT_GE(psnr(frontToBack, backToFront), 60.0);
    EXPECT_NEAR(frontToBack.at(12, 12).a, backToFront.at(12, 12).a, 1e-4f);
}

TEST(GradientOpacity, DisabledIgnoresItsTable) {
    // A disabled function whose factors are all 0 draws exactly what no function draws.
    GradientOpacity zeros = GradientOpacity::fromPoints({{0.0, 0.0}, {1.0, 0.0}});
    zeros.setEnabled(false);
    const RenderSettings plain;
    EXPECT_EQ(render(gradientRampVolume(), withGradientOpacity(plain, zeros)).pixels,
              render(gradientRampVolume(), plain).pixels);
}

TEST(GradientOpacity, PickingSeesTheVolumeAsThePictureShowsIt) {
    // A ray down -z through the ramp's centre: seen without gradient opacity, not with a step
    // above the slope, which makes every sample transparent.
    const Volume volume = gradientRampVolume();
    const TransferFunction function = constantFunction(kColour);
    const VolumeScene scene{volume, function, defaultValueDomain(volume)};
    const Ray down{{0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, -1.0f}};
    EXPECT_TRUE(visibleDistance(scene, unshaded(), down, 0.25f));
    const RenderSettings hidden =
        withGradientOpacity(unshaded(), gradientStepAt(2 * kRampSlopePerMm));
    EXPECT_FALSE(visibleDistance(scene, hidden, down, 0.25f));
}

SlicerVolumeProperty presetWithGradientOpacity(const char* gradientOpacity) {
    const std::string xml = std::string(R"(<MRML><VolumeProperty name="Test" shade="0" )") +
                            R"(scalarOpacity="4 0 0.2 255 0.2" )" +
                            R"(colorTransfer="8 0 0.8 0.5 0.25 255 0.8 0.5 0.25" )" +
                            "gradientOpacity=\"" + gradientOpacity + "\"/></MRML>";
    return parseSlicerPresets(xml, "test.xml").front();
}

TEST(GradientOpacity, SlicerPresetsApplyTheirGradientOpacity) {
    const RenderSettings plain = unshaded();
    const Image ungated = render(gradientRampVolume(), plain);
    // "4 0 0 1000 0": factor 0 at every magnitude, so nothing shows.
    const Image hidden =
        render(gradientRampVolume(),
               withGradientOpacity(
                   plain, slicerGradientOpacity(presetWithGradientOpacity("4 0 0 1000 0"))));
    EXPECT_EQ(hidden.at(4, 4).a, 0.0f);
    // Slicer's usual "4 0 1 255 1": factor 1 everywhere, the picture as without it.
    const GradientOpacity ones = slicerGradientOpacity(presetWithGradientOpacity("4 0 1 255 1"));
    EXPECT_TRUE(ones.enabled());
    EXPECT_EQ(render(gradientRampVolume(), withGradientOpacity(plain, ones)).pixels,
              ungated.pixels);
    // Such a function changes no opacity, so the renderers leave it out (no slower path, and no
    // gradients for an unshaded picture); one factor below 1 brings it back.
    EXPECT_FALSE(ones.changesOpacity());
    EXPECT_FALSE(appliesGradientOpacity(withGradientOpacity(plain, ones)));
    EXPECT_FALSE(takesGradients(withGradientOpacity(plain, ones)));
    GradientOpacity almost = ones;
    almost.drawLine(0, 0.99f, 0, 0.99f);
    EXPECT_TRUE(almost.changesOpacity());
    EXPECT_TRUE(appliesGradientOpacity(withGradientOpacity(plain, almost)));
}

TEST(GradientOpacity, APresetWithoutTheListLeavesItDisabled) {
    EXPECT_EQ(slicerGradientOpacity(SlicerVolumeProperty{}), GradientOpacity());
}

TEST(GradientOpacity, TheFastCasterMatchesTheReference) {
    // A CT-like phantom with a boundary-emphasising ramp: the fast caster takes its scalar path.
    const Volume volume = makeSheppLogan(48, SheppLoganContrast::Modified);
    const TransferFunction function = voxscope::test::faintRamp();
    const BrickGrid bricks(volume);
    VolumeScene scene{volume, function, defaultValueDomain(volume)};
    scene.bricks = &bricks;
    for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
        RenderSettings settings =
            withGradientOpacity(RenderSettings(), GradientOpacity::boundaryRamp(400.0f));
        settings.compositing = order;
        const Image fast = renderFast(scene, OrbitCamera(), settings, 48, 48);
        const Image reference = renderCpu(scene, OrbitCamera(), settings, 48, 48);
        EXPECT_GE(psnr(fast, reference), 40.0);  // the bar fast_ray_caster_test sets
        // And the function does something here: the picture differs from the ungated one.
        const Image ungated = renderCpu(scene, OrbitCamera(), RenderSettings(), 48, 48);
        EXPECT_LT(psnr(reference, ungated), 30.0);
    }
}

}  // namespace
}  // namespace voxscope::core
