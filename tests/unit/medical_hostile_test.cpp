// Medical files that lie or are broken, written by the tests themselves (a few from copies of
// the real files, skipped without them): each is refused with one line naming the file, what
// was expected and what was found, before anything the file cannot hold is allocated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/base/input_error.h"
#include "core/io/medical/medical_reader.h"
#include "core/io/medical/voxel_storage.h"
#include "dicom_writer.h"
#include "nifti_writer.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using voxscope::test::realDataFile;
using voxscope::test::ScratchDir;

// The message readMedicalVolume gives; fails the test if the file is read.
std::string readError(const std::filesystem::path& path) {
    try {
        readMedicalVolume(path);
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_THAT(message, HasSubstr(path.string()));
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
        return message;
    }
    ADD_FAILURE() << path << " was read, but should have been refused";
    return {};
}

std::string nrrdHeader(std::string_view type, std::string_view sizes, std::string_view encoding) {
    return "NRRD0004\ntype: " + std::string(type) + "\ndimension: 3\nsizes: " + std::string(sizes) +
           "\nendian: little\nencoding: " + std::string(encoding) + "\n\n";
}

std::string metaHeader(std::string_view dims, bool compressed) {
    return "ObjectType = Image\nNDims = 3\nDimSize = " + std::string(dims) +
           "\nElementType = MET_UCHAR\nCompressedData = " + (compressed ? "True" : "False") +
           "\nElementDataFile = LOCAL\n";
}

// A NIfTI-1 single-file header for int16 voxels, with the qform's code 1 and qfac -1: the third
// axis points to the patient's inferior.
std::string niftiHeader(std::int16_t nx, std::int16_t ny, std::int16_t nz) {
    std::string header =
        voxscope::test::niftiHeader({nx, ny, nz}, voxscope::test::kNiftiInt16, 16,
                                    {-1.0f, 1.0f, 2.0f, 3.0f, 1.0f, 1.0f, 1.0f, 1.0f});
    voxscope::test::putNiftiField(header, 252, std::int16_t{1});  // qform_code: scanner
    return header;
}

TEST(MedicalHostile, NrrdClaimingTenToTheFifteenVoxels) {
    const ScratchDir dir;
    const auto path = dir.write(
        "huge.nrrd", nrrdHeader("uint8", "100000 100000 100000", "raw") + std::string(300, '\x01'));
    EXPECT_THAT(readError(path), HasSubstr("expected 1000000000000000 bytes of voxels that the "
                                           "file can hold, found 300 bytes of voxel data"));
}

TEST(MedicalHostile, NrrdCutShort) {
    const ScratchDir dir;
    const auto path =
        dir.write("short.nrrd", nrrdHeader("uint16", "4 4 4", "raw") + std::string(100, '\x01'));
    EXPECT_THAT(readError(path), HasSubstr("expected 128 bytes of voxels that the file can hold, "
                                           "found 100 bytes of voxel data"));
}

TEST(MedicalHostile, NrrdWithACorruptGzipStream) {
    const ScratchDir dir;
    // A gzip header, then a deflate block of type 3, which does not exist.
    const std::string corrupt("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03\xff\xff\xff\xff", 14);
    const auto path = dir.write("corrupt.nrrd", nrrdHeader("uint8", "4 4 4", "gzip") + corrupt);
    EXPECT_THAT(readError(path),
                HasSubstr("voxel data: expected a valid compressed stream, found a "
                          "corrupt one after 0 bytes (invalid block type)"));
}

TEST(MedicalHostile, NrrdWhoseGzipStreamEndsEarly) {
    const ScratchDir dir;
    // An empty gzip member (header, empty deflate block, CRC and size): 0 of 64 bytes.
    const std::string emptyGzip(
        "\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03\x03\x00\x00\x00\x00\x00"
        "\x00\x00\x00\x00",
        20);
    const auto path = dir.write("short.nrrd", nrrdHeader("uint8", "4 4 4", "gzip") + emptyGzip);
    EXPECT_THAT(readError(path), HasSubstr("expected 64 bytes once expanded, found 0 (the "
                                           "compressed stream ends early)"));
}

TEST(MedicalHostile, NrrdWhoseDataFileIsMissing) {
    const ScratchDir dir;
    const auto path = dir.write("lonely.nhdr",
                                "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\n"
                                "encoding: raw\ndata file: gone.raw\n\n");
    try {
        readMedicalVolume(path);
        ADD_FAILURE() << "read a header without its data file";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("gone.raw: expected an existing file, found no such file"));
    }
}

TEST(MedicalHostile, MetaImageClaimingTenToTheFifteenVoxels) {
    const ScratchDir dir;
    const auto path = dir.write("huge.mha", metaHeader("100000 100000 100000", true) + "xx");
    EXPECT_THAT(readError(path),
                HasSubstr("found 2 compressed bytes (at most 2064 once expanded)"));
}

// fuzz_metaimage_reader's find (also its seed corpus's hang-trun.mha): MetaIO reads "Trun" as
// true and then loops for ever inflating a stream shorter than CompressedDataSize. Refused on
// the header, before ITK reads it.
TEST(MedicalHostile, MetaImageWhoseCompressedDataIsNeitherTrueNorFalse) {
    const ScratchDir dir;
    const std::string stream(
        "\x78\xf9\xfb\xf3\xff\xef\xff\x7f\xff\xff\xff\x67\x60\x60\x64\x60"
        "\x62\x60\x66\x00\x00\x63\x68\x07\xf9",
        25);
    const auto path = dir.write("trun.mha",
                                "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\n"
                                "ElementType = MET_SHORT\nCompressedData = Trun\n"
                                "CompressedDataSize = 50\nElementDataFile = LOCAL\n" +
                                    stream);
    EXPECT_THAT(readError(path), HasSubstr("header: expected CompressedData = True or False, "
                                           "found CompressedData = Trun"));
}

// Its second find (hang-ndims.mha): an "NDims" line without its '=' and a DimSize of 10^24
// kept MetaIO's header parser in MET_Read for good. Lines must be "Key = Value", and NDims
// must come before ElementDataFile.
TEST(MedicalHostile, MetaImageHeaderLinesMustBeKeyEqualsValueWithNDims) {
    const ScratchDir dir;
    const auto noEquals = dir.write("no-equals.mha",
                                    "ObjectType = Image\nNDims \nDimSize = 2 2 2\n"
                                    "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
                                        std::string(8, '\x01'));
    EXPECT_THAT(readError(noEquals), HasSubstr("header: expected 'Key = Value' lines, found "
                                               "'NDims'"));
    const auto noDims = dir.write("no-ndims.mha",
                                  "ObjectType = Image\nDimSize = 2 2 2\n"
                                  "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
                                      std::string(8, '\x01'));
    EXPECT_THAT(readError(noDims), HasSubstr("header: expected an NDims line, found none before "
                                             "ElementDataFile"));
}

TEST(MedicalHostile, MetaImageWithACorruptZlibStream) {
    const ScratchDir dir;
    const auto path = dir.write("corrupt.mha", metaHeader("4 4 4", true) + "not a zlib stream");
    EXPECT_THAT(readError(path), HasSubstr("expected a valid compressed stream, found a corrupt"));
}

TEST(MedicalHostile, NiftiClaimingTenToTheFourteenVoxels) {
    const ScratchDir dir;
    const auto path = dir.write("huge.nii", niftiHeader(32767, 32767, 32767) + std::string(10, 0));
    // 32767^3 int16 voxels: 2 * 35181150961663 bytes.
    EXPECT_THAT(readError(path), HasSubstr("expected 70362301923326 bytes of voxels that the file "
                                           "can hold, found 10 bytes of voxel data"));
}

TEST(MedicalHostile, NiftiCutShort) {
    const ScratchDir dir;
    const auto path = dir.write("short.nii", niftiHeader(4, 4, 4) + std::string(100, 0));
    EXPECT_THAT(readError(path), HasSubstr("expected 128 bytes of voxels that the file can hold, "
                                           "found 100 bytes"));
}

TEST(MedicalHostile, NiftiGzipThatIsNotGzip) {
    const ScratchDir dir;
    const auto path = dir.write("garbage.nii.gz", "\x1f\x8b\x08\x00 this is not deflate data");
    EXPECT_THAT(readError(path), HasSubstr("header: expected a NIfTI header (sizeof_hdr 348 or "
                                           "540), found a gzip stream that is corrupt"));
}

TEST(MedicalHostile, NiftiWithAnEmptyAxis) {
    const ScratchDir dir;
    const auto path = dir.write("empty-axis.nii", niftiHeader(4, 0, 4) + std::string(100, 0));
    EXPECT_THAT(readError(path), HasSubstr("expected dim[1..dim[0]] of at least 1, found dim[2] "
                                           "= 0"));
}

TEST(MedicalHostile, EmptyFolder) {
    const ScratchDir dir;
    std::filesystem::create_directory(dir.file("empty"));
    EXPECT_THAT(readError(dir.file("empty")), HasSubstr("expected DICOM images, found none among "
                                                        "0 files"));
}

TEST(MedicalHostile, FolderWithoutDicomImages) {
    const ScratchDir dir;
    std::filesystem::create_directory(dir.file("notes"));
    dir.write("notes/readme.txt", "no images here\n");
    EXPECT_THAT(readError(dir.file("notes")), HasSubstr("found none among 1 files"));
}

TEST(MedicalHostile, DicomWithItsPixelDataCutShort) {
    const auto original = realDataFile("formats/dicom/single/MR_small.dcm");
    VOXSCOPE_REQUIRE_DATA(original);
    const ScratchDir dir;
    const std::string bytes = voxscope::test::readFile(original);
    // MR_small's 8192 bytes of pixels end 138 bytes before the file does; 3000 fewer bytes cut
    // 2862 of them, leaving 5330. ITK and GDCM read this file as a partly filled slice.
    const auto path = dir.write("cut.dcm", bytes.substr(0, bytes.size() - 3000));
    EXPECT_THAT(readError(path),
                HasSubstr("pixel data: expected 8192 bytes, found 5330 (the file is cut short)"));
}

TEST(MedicalHostile, DicomSeriesWithAMissingSlice) {
    const auto folder = realDataFile("formats/dicom/mr-oblique");
    VOXSCOPE_REQUIRE_DATA(folder);
    const ScratchDir dir;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().filename() != "010.dcm") {
            std::filesystem::copy_file(entry.path(), dir.file(entry.path().filename().string()));
        }
    }
    EXPECT_THAT(readError(dir.file("")),
                HasSubstr("expected evenly spaced slices (not resampled), found gaps from 3.6 mm "
                          "to 7.2 mm"));
}

TEST(MedicalHandWritten, NiftiWithAFlippedAxis) {
    const ScratchDir dir;
    std::string voxels;
    for (std::int16_t v = -4; v < 4; ++v) {  // 2x2x2 voxels -4..3, x fastest
        voxels.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    const auto path = dir.write("flipped.nii", niftiHeader(2, 2, 2) + voxels);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(2));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(1.0f, 2.0f, 3.0f));
    // Stored shifted by the minimum -4; voxel (1, 0, 1) is the 6th value, 1.
    EXPECT_EQ(read.volume.units(), (DataUnits{-4.0, 1.0}));
    EXPECT_EQ(read.volume.units().value(read.volume.at(1, 0, 1)), 1.0);
    // RAS's +x, +y are LPS's -x, -y; qfac -1 turns the third axis to inferior.
    ASSERT_TRUE(read.volume.patient());
    EXPECT_EQ(read.volume.patient()->axes[0], glm::dvec3(-1, 0, 0));
    EXPECT_EQ(read.volume.patient()->axes[1], glm::dvec3(0, -1, 0));
    EXPECT_EQ(read.volume.patient()->axes[2], glm::dvec3(0, 0, -1));
}

TEST(MedicalHandWritten, NrrdInRasSpaceComesOutInLps) {
    const ScratchDir dir;
    const auto path = dir.write(
        "ras.nrrd",
        "NRRD0004\ntype: uint8\ndimension: 3\nspace: right-anterior-superior\nsizes: 2 1 1\n"
        "space directions: (2,0,0) (0,3,0) (0,0,4)\nspace origin: (10,20,30)\nencoding: raw\n\n"
        "\x05\x07");
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.spacing(), glm::vec3(2.0f, 3.0f, 4.0f));
    ASSERT_TRUE(read.volume.patient());
    EXPECT_EQ(read.volume.patient()->origin, glm::dvec3(-10, -20, 30));
    EXPECT_EQ(read.volume.patient()->axes[0], glm::dvec3(-1, 0, 0));
    EXPECT_EQ(read.volume.at(1, 0, 0), 7);
}

// Three 2x2 images of 16-bit values (as stored, signed ones in two's complement), one file
// each, named against their order along z: b.dcm lies at z = 0, c.dcm at 2.5, a.dcm at 5.
// Returns the values in z order.
using Images = std::vector<std::vector<std::uint16_t>>;
std::vector<std::uint16_t> writeSixteenBitSeries(const ScratchDir& dir, const Images& byZ,
                                                 bool isSigned, double intercept = 0.0,
                                                 double slope = 1.0) {
    const char* names[] = {"b.dcm", "c.dcm", "a.dcm"};
    std::vector<std::uint16_t> values;
    for (int z = 0; z < 3; ++z) {
        voxscope::test::DicomImage image;
        image.instanceUid += "." + std::to_string(z);
        image.position = {0.0, 0.0, 2.5 * z};
        image.intercept = intercept;
        image.slope = slope;
        image.isSigned = isSigned;
        image.columns = 2;
        image.rows = 2;
        image.pixels = byZ[std::size_t(z)];
        voxscope::test::writeDicomFile(dir.file(names[z]), image);
        values.insert(values.end(), image.pixels.begin(), image.pixels.end());
    }
    return values;
}

// -32768, -32767, -1, 0 / 1, 1000, 32766, 32767 / -1024, 1024, -32768, 32767
const Images kSigned{
    {0x8000, 0x8001, 0xffff, 0}, {1, 1000, 0x7ffe, 0x7fff}, {0xfc00, 0x0400, 0x8000, 0x7fff}};

// The series read as storeVoxels maps the same values held in one buffer of the file's type.
void expectTheSameAsStoreVoxels(const MedicalVolume& read, const std::vector<std::uint16_t>& values,
                                medical::FileVoxelType type, DataUnits fileUnits) {
    const medical::StoredVoxels expected = medical::storeVoxels(
        std::as_bytes(std::span(values)), type, glm::ivec3(2, 2, 3), glm::vec3(1.0f), fileUnits);
    ASSERT_EQ(read.volume.dims(), glm::ivec3(2, 2, 3));
    EXPECT_EQ(read.volume.type(), VoxelType::UInt16);
    EXPECT_EQ(read.volume.units(), expected.volume.units());
    EXPECT_EQ(read.volume.valueRange().min, expected.volume.valueRange().min);
    EXPECT_EQ(read.volume.valueRange().max, expected.volume.valueRange().max);
    EXPECT_EQ(read.facts.precision, expected.precision);
    for (int z = 0; z < 3; ++z) {
        for (int y = 0; y < 2; ++y) {
            for (int x = 0; x < 2; ++x) {
                EXPECT_EQ(read.volume.at(x, y, z), expected.volume.at(x, y, z)) << x << y << z;
            }
        }
    }
}

TEST(MedicalHandWritten, SignedSixteenBitDicomSeriesKeepsEveryValue) {
    const ScratchDir dir;
    const std::vector<std::uint16_t> values = writeSixteenBitSeries(dir, kSigned, true);
    const MedicalVolume read = readMedicalVolume(dir.file(""));
    EXPECT_EQ(read.facts.voxelType, "int16");
    EXPECT_TRUE(read.facts.precision.empty());
    // Shifted by the minimum -32768: stored 0 .. 65535, every value exact.
    EXPECT_EQ(read.volume.units(), (DataUnits{-32768.0, 1.0}));
    EXPECT_EQ(read.volume.valueRange().min, 0);
    EXPECT_EQ(read.volume.valueRange().max, 65535);
    const auto value = [&](int x, int y, int z) {
        return read.volume.units().value(read.volume.at(x, y, z));
    };
    EXPECT_EQ(value(0, 0, 0), -32768.0);
    EXPECT_EQ(value(1, 0, 0), -32767.0);
    EXPECT_EQ(value(0, 1, 0), -1.0);
    EXPECT_EQ(value(1, 1, 0), 0.0);
    EXPECT_EQ(value(1, 1, 1), 32767.0);
    EXPECT_EQ(value(0, 0, 2), -1024.0);
    EXPECT_EQ(value(1, 0, 2), 1024.0);
    expectTheSameAsStoreVoxels(read, values, medical::FileVoxelType::Int16, {});
}

TEST(MedicalHandWritten, SignedDicomSeriesIsShiftedByItsOwnMinimumThenRescaled) {
    const ScratchDir dir;
    const std::vector<std::uint16_t> values = writeSixteenBitSeries(
        dir, {{0xfc18, 0xfc19, 0, 1}, {5, 6, 7, 8}, {0x7fff, 0x7ffe, 0xfc18, 3}}, true, -1024.0,
        2.0);
    const MedicalVolume read = readMedicalVolume(dir.file(""));
    // Minimum -1000: stored value - (-1000), data units -1024 + 2 * value.
    EXPECT_EQ(read.volume.units(), (DataUnits{-1024.0 + 2.0 * -1000.0, 2.0}));
    EXPECT_EQ(read.volume.at(0, 0, 0), 0);
    EXPECT_EQ(read.volume.at(0, 0, 2), 33767);
    EXPECT_EQ(read.volume.valueRange().max, 33767);
    EXPECT_EQ(read.volume.units().value(read.volume.at(0, 0, 2)), -1024.0 + 2.0 * 32767.0);
    expectTheSameAsStoreVoxels(read, values, medical::FileVoxelType::Int16, {-1024.0, 2.0});
}

TEST(MedicalHandWritten, UnsignedSixteenBitDicomSeriesIsStoredAsItIs) {
    const ScratchDir dir;
    const std::vector<std::uint16_t> values = writeSixteenBitSeries(
        dir, {{0, 1, 0xfffe, 0xffff}, {1000, 0x7fff, 0x8000, 2}, {0xffff, 0, 42, 0x8001}}, false,
        5.0, 0.5);
    const MedicalVolume read = readMedicalVolume(dir.file(""));
    EXPECT_EQ(read.facts.voxelType, "uint16");
    EXPECT_EQ(read.volume.units(), (DataUnits{5.0, 0.5}));
    EXPECT_EQ(read.volume.at(1, 0, 0), 1);
    EXPECT_EQ(read.volume.at(1, 1, 0), 65535);
    EXPECT_EQ(read.volume.at(0, 0, 2), 65535);
    expectTheSameAsStoreVoxels(read, values, medical::FileVoxelType::UInt16, {5.0, 0.5});
}

TEST(MedicalHandWritten, DicomProgressComesBeforeEachFileAndCanCancel) {
    const ScratchDir dir;
    writeSixteenBitSeries(dir, kSigned, true);
    std::vector<double> fractions;
    MedicalReadOptions options;
    options.progress = [&](double fraction) {
        fractions.push_back(fraction);
        return true;
    };
    readMedicalVolume(dir.file(""), options);
    EXPECT_EQ(fractions, (std::vector<double>{0.0, 1.0 / 3.0, 2.0 / 3.0}));
    fractions.clear();
    options.progress = [&](double fraction) {
        fractions.push_back(fraction);
        return fractions.size() < 2;
    };
    EXPECT_THROW(readMedicalVolume(dir.file(""), options), LoadCancelled);
    EXPECT_EQ(fractions.size(), 2u);
}

// MetaIO trusts NDims for the length of every later array (NDims^2 for TransformMatrix): a
// huge count kept it reading for minutes. Refused before ITK sees the header.
TEST(MedicalHostile, MetaImageWithAHugeDimensionCountIsRefusedAtOnce) {
    const ScratchDir dir;
    const auto path = dir.write("ndims.mha",
                                "ObjectType = Image\nNDims = 100000\nTransformMatrix = 1 0 0\n"
                                "DimSize = 2 2 2\nElementType = MET_UCHAR\n"
                                "ElementDataFile = LOCAL\n" +
                                    std::string(8, '\0'));
    EXPECT_THAT(readError(path), HasSubstr("NDims: expected 1 to 4 dimensions, found '100000'"));
}

}  // namespace
}  // namespace voxscope::core
