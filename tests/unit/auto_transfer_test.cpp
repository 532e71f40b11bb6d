#include "core/transfer/auto_transfer.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/volume/phantom.h"
#include "core/volume/volume.h"

namespace voxscope::core {
namespace {

// An 8-bit volume of these voxels in a row (entry i is value i: the 8-bit domain).
Volume volume8(const std::vector<std::uint8_t>& values) {
    Volume volume({int(values.size()), 1, 1}, {1.0f, 1.0f, 1.0f}, VoxelType::UInt8);
    std::copy(values.begin(), values.end(), volume.voxels8().begin());
    volume.updateValueRange();
    return volume;
}

// `count` voxels of each value, in that order.
std::vector<std::uint8_t> voxels(std::initializer_list<std::pair<std::uint8_t, int>> runs) {
    std::vector<std::uint8_t> values;
    for (const auto& [value, count] : runs) {
        values.insert(values.end(), std::size_t(count), value);
    }
    return values;
}

// Neither empty nor opaque: some value the volume holds is seen, and its lowest value (the
// background of the phantoms: air around Shepp-Logan's head, Marschner-Lobb's troughs) is
// transparent.
void expectSomethingToSee(const Volume& volume, const TransferFunction& function) {
    const ValueDomain domain = defaultValueDomain(volume);
    const Histogram histogram = computeHistogram(volume, domain);
    int seen = 0;
    for (int i = 0; i < kTransferEntryCount; ++i) {
        if (histogram.counts[i] > 0 && function.entry(i).a > 0.0f) {
            ++seen;
        }
    }
    EXPECT_GT(seen, 0) << "no value the volume holds is visible";
    EXPECT_EQ(function.entry(domain.nearestEntry(volume.valueRange().min)).a, 0.0f)
        << "the background is not transparent";
}

TEST(AutoTransfer, NinetyPercentZerosAndTenPercent200) {
    const Volume volume = volume8(voxels({{0, 900}, {200, 100}}));
    AutoTransferLandmarks marks;
    const TransferFunction function =
        automaticTransferFunction(computeHistogram(volume, defaultValueDomain(volume)), &marks);
    EXPECT_EQ(function.entry(0).a, 0.0f);
    EXPECT_GT(function.entry(200).a, 0.0f);
    EXPECT_EQ(marks.backgroundPeak, 0);
    EXPECT_LT(marks.backgroundEnd, 200);
    EXPECT_TRUE(marks.hasObject);
    // The object is one value, so every percentile of it is that value.
    EXPECT_EQ(marks.median, 200);
    // The voxel order does not matter, only the counts.
    EXPECT_EQ(automaticTransferFunction(volume8(voxels({{200, 50}, {0, 900}, {200, 50}}))),
              function);
}

TEST(AutoTransfer, DenseMaterialIsMoreOpaqueAndBrighterThanTheBulk) {
    // Air 0 (70 %), tissue 100 (25 %), bone 200 (5 %): of the object, tissue is the median and
    // bone the top percent.
    const Volume volume = volume8(voxels({{0, 700}, {100, 250}, {200, 50}}));
    const TransferFunction function = automaticTransferFunction(volume);
    const glm::vec4 air = function.entry(0), tissue = function.entry(100),
                    bone = function.entry(200);
    EXPECT_EQ(air.a, 0.0f);
    EXPECT_GT(tissue.a, 0.0f);
    EXPECT_GT(bone.a, tissue.a);
    // Faint enough that 20 voxels of tissue in front of bone leave more than half of it seen.
    EXPECT_GT(std::pow(1.0f - tissue.a, 20.0f), 0.5f);
    EXPECT_GT(bone.r + bone.g + bone.b, tissue.r + tissue.g + tissue.b);
}

TEST(AutoTransfer, ANoisyBackgroundAwayFromZeroIsTransparentToItsEnd) {
    // MRI-like: background noise spread over 0..20 (60 %), the head over 80..120 (40 %).
    std::vector<std::uint8_t> values;
    for (int i = 0; i < 600; ++i) {
        values.push_back(std::uint8_t(i % 21));
    }
    for (int i = 0; i < 400; ++i) {
        values.push_back(std::uint8_t(80 + i % 41));
    }
    const TransferFunction function = automaticTransferFunction(volume8(values));
    for (int value = 0; value <= 20; ++value) {
        EXPECT_EQ(function.entry(value).a, 0.0f) << value;
    }
    for (int value = 81; value <= 120; ++value) {
        EXPECT_GT(function.entry(value).a, 0.0f) << value;
    }
}

TEST(AutoTransfer, AConstantVolumeGetsTheDefaultRamp) {
    EXPECT_EQ(automaticTransferFunction(volume8(voxels({{7, 100}}))), TransferFunction());
}

TEST(AutoTransfer, ShowsThePhantoms) {
    for (const auto contrast : {SheppLoganContrast::Original, SheppLoganContrast::Modified}) {
        const Volume sheppLogan = makeSheppLogan(48, contrast);
        const TransferFunction function = automaticTransferFunction(sheppLogan);
        expectSomethingToSee(sheppLogan, function);
        EXPECT_EQ(sheppLogan.valueRange().min, 0);  // the air around the head
        // The skull (1000) is the densest part of the head: it is seen.
        const ValueDomain domain = defaultValueDomain(sheppLogan);
        EXPECT_GT(function.classify(1000.0f, domain).a, 0.0f);
    }
    const Volume marschnerLobb = makeMarschnerLobb(41);
    expectSomethingToSee(marschnerLobb, automaticTransferFunction(marschnerLobb));
}

}  // namespace
}  // namespace voxscope::core
