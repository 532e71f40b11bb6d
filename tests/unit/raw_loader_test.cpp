#include "core/io/raw_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using voxscope::test::ScratchDir;

std::string bytes(std::initializer_list<int> values) {
    std::string out;
    for (const int v : values) {
        out += static_cast<char>(v);
    }
    return out;
}

// The error message loadRaw gives for a file with these contents; fails the test if it loads.
std::string loadError(const std::filesystem::path& path) {
    try {
        loadRaw(path);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << path << " loaded, but should have been refused";
    return {};
}

class RawLoaderErrors : public testing::Test {
protected:
    // Writes the contents, loads them, and checks the message names the file and says what was
    // expected; returns the message for the test's own checks.
    std::string refuse(std::string_view contents) {
        const auto path = m_dir.write("bad.raw", contents);
        const std::string message = loadError(path);
        EXPECT_THAT(message, HasSubstr(path.string()));
        EXPECT_THAT(message, HasSubstr("expected"));
        return message;
    }
    ScratchDir m_dir;
};

TEST(RawLoader, Loads8BitVoxelsInFileOrder) {
    ScratchDir dir;
    const auto path = dir.write("tiny.raw", "3 2 1\n1 2 3.5\n" + bytes({10, 20, 30, 40, 50, 60}));
    const Volume volume = loadRaw(path);
    EXPECT_EQ(volume.dims(), glm::ivec3(3, 2, 1));
    EXPECT_EQ(volume.spacing(), glm::vec3(1.0f, 2.0f, 3.5f));
    EXPECT_EQ(volume.type(), VoxelType::UInt8);
    EXPECT_EQ(volume.at(0, 0, 0), 10);
    EXPECT_EQ(volume.at(2, 0, 0), 30);
    EXPECT_EQ(volume.at(0, 1, 0), 40);
    EXPECT_EQ(volume.at(2, 1, 0), 60);
    EXPECT_EQ(volume.valueRange().min, 10);
    EXPECT_EQ(volume.valueRange().max, 60);
}

TEST(RawLoader, Loads16BitLittleEndianWhenThePayloadIsTwiceTheVoxelCount) {
    ScratchDir dir;
    // 0x0102 = 258, 0xFFFF = 65535, little-endian: low byte first.
    const auto path = dir.write("tiny16.raw", "2 1 1\n1 1 1\n" + bytes({0x02, 0x01, 0xFF, 0xFF}));
    const Volume volume = loadRaw(path);
    EXPECT_EQ(volume.type(), VoxelType::UInt16);
    EXPECT_EQ(volume.at(0, 0, 0), 258);
    EXPECT_EQ(volume.at(1, 0, 0), 65535);
    EXPECT_EQ(volume.valueRange().min, 258);
    EXPECT_EQ(volume.valueRange().max, 65535);
}

TEST(RawLoader, ToleratesCrlfAndExtraSpaces) {
    ScratchDir dir;
    // Payload bytes that look like text (' ', '\r', '\n') stay voxels: only two lines are header.
    const auto path = dir.write("crlf.raw", "  2   1 1 \r\n\t0.5  0.5 1e0  \r\n" + bytes({32, 10}));
    const Volume volume = loadRaw(path);
    EXPECT_EQ(volume.dims(), glm::ivec3(2, 1, 1));
    EXPECT_EQ(volume.spacing(), glm::vec3(0.5f, 0.5f, 1.0f));
    EXPECT_EQ(volume.at(0, 0, 0), 32);
    EXPECT_EQ(volume.at(1, 0, 0), 10);
}

TEST(RawLoader, ReportsProgressAndCanBeCancelled) {
    ScratchDir dir;
    const auto path = dir.write("tiny.raw", "2 2 1\n1 1 1\n" + bytes({1, 2, 3, 4}));
    std::vector<double> reported;
    const Volume volume = loadRaw(path, [&](double fraction) {
        reported.push_back(fraction);
        return true;
    });
    EXPECT_EQ(volume.at(1, 1, 0), 4);
    ASSERT_FALSE(reported.empty());
    EXPECT_EQ(reported.back(), 1.0);
    EXPECT_THROW(loadRaw(path, [](double) { return false; }), LoadCancelled);
}

TEST_F(RawLoaderErrors, EmptyFile) { EXPECT_THAT(refuse(""), HasSubstr("empty file")); }

TEST_F(RawLoaderErrors, OneHeaderLineOnly) { EXPECT_THAT(refuse("2 2 2\n"), HasSubstr("line 2")); }

TEST_F(RawLoaderErrors, NoNewlineAtAll) { EXPECT_THAT(refuse("2 2 2"), HasSubstr("line 1")); }

TEST_F(RawLoaderErrors, NonNumericDimension) {
    EXPECT_THAT(refuse("2 two 2\n1 1 1\n" + std::string(8, 'x')), HasSubstr("'two'"));
}

TEST_F(RawLoaderErrors, NegativeDimension) {
    EXPECT_THAT(refuse("2 -2 2\n1 1 1\n" + std::string(8, 'x')), HasSubstr("'-2'"));
}

TEST_F(RawLoaderErrors, ZeroDimension) {
    EXPECT_THAT(refuse("2 0 2\n1 1 1\n"), HasSubstr("positive integer"));
}

TEST_F(RawLoaderErrors, TwoDimensionsOnly) {
    EXPECT_THAT(refuse("2 2\n1 1 1\n" + std::string(4, 'x')), HasSubstr("three positive integers"));
}

TEST_F(RawLoaderErrors, DimensionProductOverflows64Bits) {
    // 2^32 cubed is 2^96 voxels.
    EXPECT_THAT(refuse("4294967296 4294967296 4294967296\n1 1 1\n" + std::string(8, 'x')),
                HasSubstr("overflows"));
}

TEST_F(RawLoaderErrors, DimensionTooLargeToParse) {
    EXPECT_THAT(refuse("99999999999999999999999 1 1\n1 1 1\n"), HasSubstr("64 bits"));
}

TEST_F(RawLoaderErrors, NonPositiveSpacing) {
    EXPECT_THAT(refuse("1 1 1\n1 0 1\nx"), HasSubstr("line 2"));
    EXPECT_THAT(refuse("1 1 1\n1 -1 1\nx"), HasSubstr("positive number"));
    EXPECT_THAT(refuse("1 1 1\n1 nan 1\nx"), HasSubstr("'nan'"));
}

TEST_F(RawLoaderErrors, PayloadOneByteShort) {
    const std::string message = refuse("2 2 2\n1 1 1\n" + std::string(7, 'x'));
    EXPECT_THAT(message, HasSubstr("8 bytes (8-bit) or 16 bytes (16-bit)"));
    EXPECT_THAT(message, HasSubstr("found 7 bytes"));
}

TEST_F(RawLoaderErrors, PayloadOneByteLong) {
    const std::string message = refuse("2 2 2\n1 1 1\n" + std::string(9, 'x'));
    EXPECT_THAT(message, HasSubstr("8 bytes (8-bit) or 16 bytes (16-bit)"));
    EXPECT_THAT(message, HasSubstr("found 9 bytes"));
}

TEST_F(RawLoaderErrors, ThreeBytesPerVoxel) {
    const std::string message = refuse("2 2 2\n1 1 1\n" + std::string(24, 'x'));
    EXPECT_THAT(message, HasSubstr("8 bytes (8-bit) or 16 bytes (16-bit) for 2x2x2 voxels"));
    EXPECT_THAT(message, HasSubstr("found 24 bytes"));
}

TEST_F(RawLoaderErrors, HugeHeaderWithTinyPayloadFailsBeforeAllocating) {
    // 2^20 cubed voxels would be 1 TiB: the size check must refuse it, not the allocator.
    EXPECT_THAT(refuse("1048576 1048576 1048576\n1 1 1\nxyz"), HasSubstr("found 3 bytes"));
}

// A PNG renamed .raw: its bytes are quoted escaped, never raw (mojibake in a message box).
TEST_F(RawLoaderErrors, ABinaryFilesBytesAreQuotedEscaped) {
    const std::string message = refuse(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\n", 17));
    EXPECT_THAT(message, HasSubstr("found '\\x89PNG\\x0d'"));
    for (const char c : message) {
        EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "byte " << int(static_cast<unsigned char>(c));
    }
}

TEST(InputError, QuotedTextIsCutAfter48Bytes) {
    EXPECT_EQ(core::quoteFound(std::string(50, 'a')), "'" + std::string(48, 'a') + "...'");
    EXPECT_EQ(core::quoteFound("tab\there"), "'tab\\x09here'");
}

TEST(RawLoader, RefusesADirectory) {
    ScratchDir dir;
    const auto path = dir.file("folder.raw");
    std::filesystem::create_directory(path);
    const std::string message = loadError(path);
    EXPECT_THAT(message, HasSubstr(path.string()));
    EXPECT_THAT(message, HasSubstr("expected a raw volume file, found a directory"));
}

TEST(RawLoader, RefusesAMissingFile) {
    ScratchDir dir;
    const auto path = dir.file("missing.raw");
    const std::string message = loadError(path);
    EXPECT_THAT(message, HasSubstr(path.string()));
    EXPECT_THAT(message, HasSubstr("expected an existing raw volume file, found no such file"));
}

}  // namespace
}  // namespace voxscope::core
