// Medical files that lie or are broken, written by the tests themselves (a few from copies of
// the real files, skipped without them): each is refused with one line naming the file, what
// was expected and what was found, before anything the file cannot hold is allocated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "core/base/input_error.h"
#include "core/io/medical/medical_reader.h"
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

// A NIfTI-1 single-file header (348 bytes and 4 of extension flag) for int16 voxels, with the
// qform's code 1 and qfac -1: the third axis points to the patient's inferior.
std::string niftiHeader(std::int16_t nx, std::int16_t ny, std::int16_t nz) {
    std::string header(352, '\0');
    const auto put = [&](std::size_t at, auto value) {
        std::memcpy(header.data() + at, &value, sizeof value);
    };
    put(0, std::int32_t{348});
    const std::int16_t dim[8] = {3, nx, ny, nz, 1, 1, 1, 1};
    std::memcpy(header.data() + 40, dim, sizeof dim);
    put(70, std::int16_t{4});   // DT_INT16
    put(72, std::int16_t{16});  // bitpix
    const float pixdim[8] = {-1.0f, 1.0f, 2.0f, 3.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    std::memcpy(header.data() + 76, pixdim, sizeof pixdim);
    put(108, 352.0f);           // vox_offset
    put(252, std::int16_t{1});  // qform_code: scanner
    std::memcpy(header.data() + 344, "n+1", 4);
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

}  // namespace
}  // namespace voxscope::core
