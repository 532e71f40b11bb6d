// NaN voxels of float files are "no data": stored apart, left out of the value range and the
// histogram, counted by `info` as "nan_voxels".
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_run.h"
#include "core/io/medical/voxel_storage.h"
#include "core/volume/histogram.h"
#include "core/volume/value_domain.h"
#include "nifti_writer.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

medical::StoredVoxels storeFloats(const std::vector<float>& values) {
    const auto bytes = std::as_bytes(std::span(values));
    return medical::storeVoxels(bytes, medical::FileVoxelType::Float32,
                                glm::ivec3(int(values.size()), 1, 1), glm::vec3(1.0f), {});
}

double value(const Volume& volume, int x) { return volume.units().value(volume.at(x, 0, 0)); }

TEST(NoData, NaNIsStoredApartAndLeftOutOfTheRange) {
    const medical::StoredVoxels s = storeFloats({409.0f, kNaN, 500.0f, 410.0f, kNaN});
    const Volume& volume = s.volume;
    ASSERT_EQ(volume.noData(), std::optional<std::uint16_t>(0));
    // Integral values span 91 levels: exact, from stored 1 up (409 -> 1, 500 -> 92).
    EXPECT_TRUE(s.precision.empty());
    EXPECT_EQ(volume.at(1, 0, 0), 0);
    EXPECT_EQ(volume.at(0, 0, 0), 1);
    EXPECT_EQ(volume.at(2, 0, 0), 92);
    EXPECT_EQ(value(volume, 3), 410.0);
    EXPECT_EQ(volume.noDataVoxels(), 2u);
    EXPECT_EQ(volume.units().value(volume.valueRange().min), 409.0);
    EXPECT_EQ(volume.units().value(volume.valueRange().max), 500.0);
}

TEST(NoData, RoundedValuesKeepTheLevelsAboveNoData) {
    // 0 .. 1 over 65534 steps (stored 1 .. 65535): 0.5 is 32767 steps up, stored 32768.
    const medical::StoredVoxels s = storeFloats({0.0f, 0.5f, kNaN, 1.0f});
    EXPECT_EQ(s.volume.at(0, 0, 0), 1);
    EXPECT_EQ(s.volume.at(1, 0, 0), 32768);
    EXPECT_EQ(s.volume.at(2, 0, 0), 0);
    EXPECT_EQ(s.volume.at(3, 0, 0), 65535);
    EXPECT_NEAR(value(s.volume, 0), 0.0, 1e-12);
    EXPECT_NEAR(value(s.volume, 3), 1.0, 1e-12);
    EXPECT_NEAR(value(s.volume, 1), 32767.0 / 65534.0, 1e-12);
    EXPECT_EQ(s.precision.substr(0, 29), "rounded to 65535 levels: step");
}

TEST(NoData, WithoutNaNNothingIsReserved) {
    const medical::StoredVoxels s = storeFloats({-kInf, 2.0f, kInf, 7.0f});
    EXPECT_FALSE(s.volume.noData().has_value());
    EXPECT_EQ(s.volume.noDataVoxels(), 0u);
    // Infinities take the finite ends: -inf as 2, +inf as 7.
    EXPECT_EQ(value(s.volume, 0), 2.0);
    EXPECT_EQ(value(s.volume, 2), 7.0);
    EXPECT_EQ(s.volume.at(0, 0, 0), 0);
}

TEST(NoData, TheHistogramLeavesNoDataOut) {
    const medical::StoredVoxels s = storeFloats({409.0f, kNaN, 500.0f, 410.0f, kNaN});
    const ValueDomain domain = defaultValueDomain(s.volume);
    EXPECT_EQ(domain.low, 1.0f);
    EXPECT_EQ(domain.high, 92.0f);
    // Clamped to the ends, stored 0 would count in bin 0 beside 409 and 410.
    const Histogram histogram = computeHistogram(s.volume, domain, OutsideValues::ClampToEnds);
    EXPECT_EQ(histogram.total(), 3u);
    // Entry of stored v: (v - 1) * 255 / 91, nearest: 409 -> 0, 410 -> 2.8 -> 3, 500 -> 255.
    EXPECT_EQ(histogram.counts[0], 1u);
    EXPECT_EQ(histogram.counts[3], 1u);
    EXPECT_EQ(histogram.counts[255], 1u);
}

// A NIfTI-1 file of float32 voxels along x, 1 mm apart.
std::string niftiFloats(const std::vector<float>& values) {
    std::string file = test::niftiHeader({std::int16_t(values.size()), 1, 1}, test::kNiftiFloat32,
                                         32, {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f});
    file.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
    return file;
}

TEST(NoData, InfoCountsNaNVoxelsOfANifti) {
    const test::ScratchDir dir;
    const auto path =
        dir.write("nan.nii", niftiFloats({kNaN, 409.0f, 1200.5f, kNaN, kNaN, 409.0f}));
    const test::CliRun result = test::runCommandLine({"info", path.string()});
    ASSERT_EQ(result.status, 0) << result.err;
    const auto info = nlohmann::json::parse(result.out);
    EXPECT_EQ(info["type"], "float32");
    EXPECT_EQ(info["nan_voxels"], 3);
    EXPECT_NEAR(info["min"].get<double>(), 409.0, 1e-9);
    EXPECT_NEAR(info["max"].get<double>(), 1200.5, 1e-9);
    std::uint64_t counted = 0;
    for (const auto& count : info["histogram"]) {
        counted += count.get<std::uint64_t>();
    }
    EXPECT_EQ(counted, 3u);  // the three finite values
}

TEST(NoData, InfoOfAFloatFileWithoutNaNCountsNone) {
    const test::ScratchDir dir;
    const auto path = dir.write("one.nii", niftiFloats({1.0f, 2.0f}));
    const test::CliRun result = test::runCommandLine({"info", path.string()});
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(nlohmann::json::parse(result.out)["nan_voxels"], 0);
}

}  // namespace
}  // namespace voxscope::core
