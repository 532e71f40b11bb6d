// DICOM pixel cells as PS3.5 8.1.1 and PS3.3 C.7.6.3.1 define them, in files the test writes:
// stored bits and HighBit, sign extension, one-bit cells, byte orders and deflated data sets.
// Every expected value is worked out by hand from the cell's bits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "core/base/input_error.h"
#include "core/io/medical/medical_reader.h"
#include "core/io/medical/pixel_cells.h"
#include "dicom_pixel_writer.h"
#include "test_files.h"
#include "volume_values.h"

namespace voxscope::core {
namespace {

using medical::CellBits;
using test::dataValues;
using test::DicomPixels;
using test::ScratchDir;

template <class T>
std::vector<T> keptCells(std::vector<T> cells, CellBits bits) {
    medical::keepStoredBits(std::as_writable_bytes(std::span(cells)), bits);
    return cells;
}

MedicalVolume readWritten(const DicomPixels& image) {
    const ScratchDir dir;
    return readMedicalVolume(dir.write("image.dcm", test::dicomPixelFile(image)));
}

TEST(PixelCells, ThirteenSignedBitsExtendFromTheHighBit) {
    // 0x1830 is 1 1000 0011 0000: bit 12 set, so 6192 - 8192 = -2000. 0x0768 is 1896.
    // 0xF830 is -2000 already extended; 0xE768 has bits above HighBit set (an overlay) over 1896.
    const std::vector<std::uint16_t> cells{0x1830, 0xF830, 0x0768, 0xE768, 0x1FFF, 0x1000};
    const std::vector<std::uint16_t> kept = keptCells(cells, {16, 13, 12, true});
    std::vector<std::int16_t> values(kept.size());
    std::memcpy(values.data(), kept.data(), kept.size() * 2);
    EXPECT_THAT(values, testing::ElementsAre(-2000, -2000, 1896, 1896, -1, -4096));
}

TEST(PixelCells, UnsignedStoredBitsDropWhatLiesAboveTheHighBit) {
    // Twelve bits: 0xF123 holds 0x123 = 291 under four overlay bits.
    EXPECT_THAT(keptCells<std::uint16_t>({0xF123, 0x0FFF}, {16, 12, 11, false}),
                testing::ElementsAre(291, 4095));
}

TEST(PixelCells, AHighBitAboveTheStoredBitsShiftsThemDown) {
    // Twelve bits in bits 4..15: 0x8000 holds 0x800, the sign bit alone: -2048; 0x7FF0, 2047.
    const std::vector<std::uint16_t> kept =
        keptCells<std::uint16_t>({0x8000, 0x7FF0, 0x000F}, {16, 12, 15, true});
    EXPECT_EQ(std::int16_t(kept[0]), -2048);
    EXPECT_EQ(std::int16_t(kept[1]), 2047);
    EXPECT_EQ(kept[2], 0);  // only bits below the stored ones
}

TEST(PixelCells, EightAndThirtyTwoBitCells) {
    const std::vector<std::uint8_t> kept8 = keptCells<std::uint8_t>({0x40, 0x3F}, {8, 7, 6, true});
    EXPECT_EQ(std::int8_t(kept8[0]), -64);
    EXPECT_EQ(std::int8_t(kept8[1]), 63);
    const std::vector<std::uint32_t> kept32 =
        keptCells<std::uint32_t>({0x00800000u, 0xFF7FFFFFu}, {32, 24, 23, true});
    EXPECT_EQ(std::int32_t(kept32[0]), -8388608);
    EXPECT_EQ(std::int32_t(kept32[1]), 8388607);
}

TEST(PixelCells, OneBitCellsUnpackLowestBitFirst) {
    // 0x19 is 0001 1001: pixels 0, 3 and 4 set; the next byte's lowest bit is pixel 8.
    const std::array<std::byte, 2> packed{std::byte{0x19}, std::byte{0x01}};
    std::vector<std::uint8_t> out(9);
    medical::unpackBits(packed, out);
    EXPECT_THAT(out, testing::ElementsAre(1, 0, 0, 1, 1, 0, 0, 0, 1));
}

// One row of signed cells of 16 bits allocated, bitsStored of them stored, HighBit the top one.
DicomPixels signedRow(std::string_view syntax, int bitsStored, std::vector<std::uint32_t> cells) {
    DicomPixels image;
    image.transferSyntax = std::string(syntax);
    image.bitsStored = bitsStored;
    image.highBit = bitsStored - 1;
    image.isSigned = true;
    image.columns = int(cells.size());
    image.rows = 1;
    image.cells = std::move(cells);
    return image;
}

TEST(DicomPixelValues, SignedThirteenBitsWithRescale) {
    // -2000, 1896 under overlay bits, 1896, 0.
    DicomPixels image = signedRow(test::kExplicitLittle, 13, {0x1830, 0xE768, 0x0768, 0x0000});
    image.slope = 2.0;
    image.intercept = -1000.0;
    const MedicalVolume read = readWritten(image);
    EXPECT_EQ(read.facts.voxelType, "int16");
    // value = slope * stored + intercept, after the sign extension.
    EXPECT_THAT(dataValues(read.volume), testing::ElementsAre(-5000, 2792, 2792, -1000));
}

TEST(DicomPixelValues, SignedTwelveBitsInImplicitLittleEndian) {
    const DicomPixels image = signedRow(test::kImplicitLittle, 12, {0x0800, 0x07FF, 0xFFFF});
    EXPECT_THAT(dataValues(readWritten(image).volume), testing::ElementsAre(-2048, 2047, -1));
}

TEST(DicomPixelValues, DeflatedDataSetReadsAsTheSameImageUncompressed) {
    DicomPixels image;
    image.columns = 2;
    image.rows = 2;
    image.cells = {1, 2, 3, 65535};
    image.transferSyntax = std::string(test::kDeflatedLittle);
    EXPECT_THAT(dataValues(readWritten(image).volume), testing::ElementsAre(1, 2, 3, 65535));
}

TEST(DicomPixelValues, DeflatedPixelsMayBeFarLargerThanTheFile) {
    DicomPixels image;
    image.columns = 32;
    image.rows = 32;
    image.cells.assign(32 * 32, 7);  // 2048 bytes of pixels deflate to a few dozen
    image.transferSyntax = std::string(test::kDeflatedLittle);
    const std::string bytes = test::dicomPixelFile(image);
    ASSERT_LT(bytes.size(), 2048u / 4);
    const ScratchDir dir;
    const MedicalVolume read = readMedicalVolume(dir.write("flat.dcm", bytes));
    EXPECT_EQ(read.volume.dims(), glm::ivec3(32, 32, 1));
    EXPECT_EQ(read.volume.valueRange().min, 7);
    EXPECT_EQ(read.volume.valueRange().max, 7);
}

TEST(DicomPixelValues, DeflatedDataSetCutShortIsRefused) {
    DicomPixels image;
    image.columns = 64;
    image.rows = 64;
    for (std::uint32_t i = 0; i < 64 * 64; ++i) {
        image.cells.push_back((i * 2654435761u) >> 16);  // hardly compressible
    }
    image.transferSyntax = std::string(test::kDeflatedLittle);
    const std::string bytes = test::dicomPixelFile(image);
    const ScratchDir dir;
    // 100 bytes off the end of 8 KiB of pixels: the headers are whole, the stream is not.
    const auto path = dir.write("cut.dcm", bytes.substr(0, bytes.size() - 100));
    try {
        readMedicalVolume(path);
        ADD_FAILURE() << "a cut deflated data set was read";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), testing::HasSubstr("found a file GDCM cannot read"));
    }
}

// An RT Dose of whole 32-bit big-endian cells: 0x00012345 = 74565, 0x00010000 = 65536, 40000
// and 0x00011000 = 69632 grey levels of 2.5e-5 Gy. Read with the halves of each cell exchanged
// (16-bit word swapping) they would be 0x23450001 and so on, thousands of gray.
DicomPixels rtDose(std::string_view transferSyntax) {
    DicomPixels dose;
    dose.modality = "RTDOSE";
    dose.transferSyntax = std::string(transferSyntax);
    dose.bitsAllocated = 32;
    dose.bitsStored = 32;
    dose.highBit = 31;
    dose.columns = 2;
    dose.rows = 2;
    dose.doseScale = 2.5e-5;
    dose.cells = {0x00012345u, 0x00010000u, 40000u, 0x00011000u};
    return dose;
}

TEST(DicomPixelValues, BigEndianThirtyTwoBitDoseWithDoseGridScaling) {
    for (const std::string_view syntax : {test::kExplicitBig, test::kExplicitLittle}) {
        const MedicalVolume read = readWritten(rtDose(syntax));
        EXPECT_EQ(read.facts.voxelType, "uint32") << syntax;
        EXPECT_TRUE(read.facts.precision.empty()) << "74565 - 40000 levels fit 16 bits exactly";
        const std::vector<double> values = dataValues(read.volume);
        ASSERT_EQ(values.size(), 4u);
        EXPECT_NEAR(values[0], 1.864125, 1e-9) << syntax;
        EXPECT_NEAR(values[1], 1.6384, 1e-9) << syntax;
        EXPECT_NEAR(values[2], 1.0, 1e-9) << syntax;
        EXPECT_NEAR(values[3], 1.7408, 1e-9) << syntax;
    }
}

TEST(DicomPixelValues, BigEndianSignedThirteenBits) {
    const DicomPixels image = signedRow(test::kExplicitBig, 13, {0x1830, 0x0768});
    EXPECT_THAT(dataValues(readWritten(image).volume), testing::ElementsAre(-2000, 1896));
}

DicomPixels oneBitImage(int columns, int rows, std::vector<std::uint32_t> cells) {
    DicomPixels image;
    image.bitsAllocated = 1;
    image.bitsStored = 1;
    image.highBit = 0;
    image.columns = columns;
    image.rows = rows;
    image.cells = std::move(cells);
    return image;
}

TEST(DicomPixelValues, OneBitSegmentationReadsAsZeroAndOne) {
    const MedicalVolume read = readWritten(oneBitImage(3, 3, {1, 0, 0, 1, 1, 0, 0, 0, 1}));
    EXPECT_EQ(read.volume.type(), VoxelType::UInt8);
    EXPECT_THAT(dataValues(read.volume), testing::ElementsAre(1, 0, 0, 1, 1, 0, 0, 0, 1));
}

TEST(DicomPixelValues, OneBitCellsTakeAnEighthOfWhatTheyBecome) {
    // 128 x 128 cells are 2048 bytes in the file and 16384 voxels once unpacked; every third
    // cell is set: 16384 / 3 rounded up, 5462 ones (cells 0, 3, ..., 16383).
    std::vector<std::uint32_t> cells;
    for (int i = 0; i < 128 * 128; ++i) {
        cells.push_back(i % 3 == 0 ? 1 : 0);
    }
    const MedicalVolume read = readWritten(oneBitImage(128, 128, std::move(cells)));
    const std::vector<double> values = dataValues(read.volume);
    EXPECT_EQ(std::count(values.begin(), values.end(), 1.0), 5462);
    EXPECT_EQ(values[3], 1.0);
    EXPECT_EQ(values[4], 0.0);
    EXPECT_EQ(values[16383], 1.0);
}

}  // namespace
}  // namespace voxscope::core
