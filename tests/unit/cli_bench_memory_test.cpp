// `voxscope bench`'s "peak_voxel_bytes" and "first_picture_ms" (contracts section 6).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"
#include "test_files.h"

namespace voxscope::cli {
namespace {

// A raw file of 40 x 30 x 20 voxels, a ramp along x (values 0 .. 39 times 5 (8-bit) or 700
// (16-bit)).
std::string rampFile(int bytesPerVoxel) {
    std::string text = "40 30 20\n1 1 1\n";
    for (int i = 0; i < 40 * 30 * 20; ++i) {
        const int value = (i % 40) * (bytesPerVoxel == 1 ? 5 : 700);
        text.push_back(char(value & 0xFF));
        if (bytesPerVoxel == 2) {
            text.push_back(char(value >> 8));
        }
    }
    return text;
}

nlohmann::json bench(const std::string& path, const std::string& gradients) {
    const test::CliRun result =
        test::runCommandLine({"bench", path, "--renderer", "cpu", "--size", "16x16", "--frames",
                              "1", "--gradients", gradients});
    EXPECT_EQ(result.status, 0) << result.err;
    return nlohmann::json::parse(result.out);
}

// The scan's part: a count per raw value (8 bytes each), and 4 bytes a range for the 5 x 4 x 3
// bricks of 8^3 and the 10 x 8 x 5 cell blocks of 4^3.
constexpr std::uint64_t kRangeBytes = (5 * 4 * 3 + 10 * 8 * 5) * 4;
constexpr std::uint64_t kVoxels = 40 * 30 * 20;
constexpr std::uint64_t kReadPadding = 4;  // core::Volume::kReadPadding

TEST(CliBenchMemory, SixteenBitVoxelDataIsTheVolumeAndItsScan) {
    test::ScratchDir dir;
    const std::string path = dir.write("ramp16.raw", rampFile(2)).string();
    // 48,000 bytes of voxels, 4 of padding, 524,288 of counts, 1,840 of ranges.
    const std::uint64_t alone = kVoxels * 2 + kReadPadding + 65536 * 8 + kRangeBytes;
    const nlohmann::json onTheFly = bench(path, "on-the-fly");
    EXPECT_EQ(onTheFly["gradients"], "on-the-fly");
    EXPECT_EQ(onTheFly["peak_voxel_bytes"].get<std::uint64_t>(), alone);
    // Precomputed gradients are 4 bytes a voxel more.
    const nlohmann::json precomputed = bench(path, "precomputed");
    EXPECT_EQ(precomputed["gradients"], "precomputed");
    EXPECT_EQ(precomputed["peak_voxel_bytes"].get<std::uint64_t>(), alone + kVoxels * 4);
}

TEST(CliBenchMemory, EightBitVoxelDataIsTheVolumeAndItsScan) {
    test::ScratchDir dir;
    const std::string path = dir.write("ramp8.raw", rampFile(1)).string();
    const nlohmann::json result = bench(path, "on-the-fly");
    EXPECT_EQ(result["peak_voxel_bytes"].get<std::uint64_t>(),
              kVoxels + kReadPadding + 256 * 8 + kRangeBytes);
}

TEST(CliBenchMemory, FirstPictureSpansTheLoadAndTheFirstFrame) {
    test::ScratchDir dir;
    const std::string path = dir.write("ramp16.raw", rampFile(2)).string();
    const nlohmann::json result = bench(path, "on-the-fly");
    // Measured from the load's start to the first frame's end, so it holds both intervals.
    EXPECT_GE(result["first_picture_ms"].get<double>(),
              result["load_ms"].get<double>() + result["first_frame_ms"].get<double>());
}

}  // namespace
}  // namespace voxscope::cli
