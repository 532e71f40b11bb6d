// Files of formats Voxscope does not read are named for what they are (by their magic bytes,
// or an Analyze header's size field), and raw volumes are never mistaken for one of them.
#include "core/io/foreign_format.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/base/input_error.h"
#include "core/io/volume_source.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using voxscope::test::ScratchDir;

std::string openError(const std::filesystem::path& path) {
    try {
        openVolume(path.string());
    } catch (const InputError& error) {
        return error.what();
    }
    ADD_FAILURE() << path << " opened";
    return {};
}

struct ForeignCase {
    const char* fileName;
    std::string bytes;
    const char* named;
};

class ForeignFormats : public testing::TestWithParam<ForeignCase> {};

TEST_P(ForeignFormats, AreNamedAndTheReadFormatsListed) {
    const ScratchDir dir;
    const auto path = dir.write(GetParam().fileName, GetParam().bytes + std::string(400, 'x'));
    const std::string message = openError(path);
    EXPECT_THAT(message, HasSubstr(path.string()));
    EXPECT_THAT(message, HasSubstr(GetParam().named));
    EXPECT_THAT(message, HasSubstr("which Voxscope does not read"));
    EXPECT_THAT(message, HasSubstr("NIfTI (.nii, .nii.gz)"));
}

std::string analyzeSizeField(bool bigEndian) {
    // sizeof_hdr = 348 = 0x15c as a 32-bit integer.
    return bigEndian ? std::string("\0\0\x01\x5c", 4) : std::string("\x5c\x01\0\0", 4);
}

INSTANTIATE_TEST_SUITE_P(
    MagicBytes, ForeignFormats,
    testing::Values(ForeignCase{"brain.mnc", std::string("\x89HDF\r\n\x1a\n", 8), "HDF5"},
                    ForeignCase{"brain.h5", std::string("\x89HDF\r\n\x1a\n", 8), "HDF5"},
                    ForeignCase{"old.mnc", std::string("CDF\x01", 4), "MINC 1"},
                    ForeignCase{"scan.raw.gz", std::string("\x1f\x8b\x08\0", 4), "gzip"},
                    ForeignCase{"study.zip", std::string("PK\x03\x04", 4), "ZIP"},
                    ForeignCase{"stack.tif", std::string("II*\0", 4), "TIFF"},
                    ForeignCase{"shot.png", std::string("\x89PNG\r\n", 6), "PNG"},
                    ForeignCase{"scan.par", "# === DATA DESCRIPTION FILE ===\n", "PAR/REC"},
                    ForeignCase{"head.hdr", analyzeSizeField(false), "Analyze 7.5"},
                    ForeignCase{"head-be.hdr", analyzeSizeField(true), "Analyze 7.5"},
                    ForeignCase{"mystery.bin", std::string("\x01\x02\x03\x04", 4),
                                "a binary file of a kind Voxscope does not know"}));

TEST(ForeignFormat, ARawVolumeIsNoneOfThem) {
    const ScratchDir dir;
    const auto path = dir.write("tiny.raw", std::string("2 1 1\n1 1 1\n", 12) + "\x05\x07");
    EXPECT_EQ(foreignFormatOf(path), std::nullopt);
    const Volume volume = openVolume(path.string());
    EXPECT_EQ(volume.dims(), glm::ivec3(2, 1, 1));
}

TEST(ForeignFormat, ATextFileWithABadFirstLineKeepsTheRawParsersMessage) {
    const ScratchDir dir;
    const auto path = dir.write("notes.txt", "hello world\n1 1 1\n");
    EXPECT_EQ(foreignFormatOf(path), std::nullopt);
    EXPECT_THAT(openError(path), HasSubstr("three positive integers 'X Y Z'"));
}

TEST(ForeignFormat, AnAnalyzeSizeFieldCountsOnlyInAHdrFile) {
    // The voxels of a .img may start with the bytes of 348 too: only the .hdr is the header.
    const ScratchDir dir;
    const auto named = foreignFormatOf(dir.write("voxels.img", analyzeSizeField(false)));
    ASSERT_TRUE(named.has_value());
    EXPECT_THAT(*named, testing::Not(HasSubstr("Analyze")));
}

}  // namespace
}  // namespace voxscope::core
