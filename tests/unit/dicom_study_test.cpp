// Study folders written by hand (tests/common/dicom_writer.h): subfolders, a DICOMDIR, a
// localiser inside a series, a named file opening its own stack, a single image's thickness.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/medical/medical_reader.h"
#include "dicom_writer.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using voxscope::test::ScratchDir;

constexpr const char* kSeries = "1.2.826.0.1.3680043.2.1125.31";

// An axial 3x2 image of kSeries at z mm whose pixels all hold value.
test::DicomImage axialImage(int index, double z, std::uint16_t value) {
    test::DicomImage image;
    image.seriesUid = kSeries;
    image.instanceUid = std::string(kSeries) + "." + std::to_string(index);
    image.position = {-10.0, -20.0, z};
    image.columns = 3;
    image.rows = 2;
    image.pixels.assign(6, value);
    return image;
}

// A sagittal 4x4 scout in the same series: rows towards posterior, columns down.
test::DicomImage scoutImage() {
    test::DicomImage image = axialImage(99, 0.0, 500);
    image.rowDirection = {0.0, 1.0, 0.0};
    image.columnDirection = {0.0, 0.0, -1.0};
    image.columns = image.rows = 4;
    image.pixels.assign(16, 500);
    return image;
}

// Four axial images 2.5 mm apart (pixel value 10 + index) and the scout, in folder.
void writeSeriesWithScout(const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    for (int i = 0; i < 4; ++i) {
        test::writeDicomFile(folder / ("ax" + std::to_string(i) + ".dcm"),
                             axialImage(i, 2.5 * i, std::uint16_t(10 + i)));
    }
    test::writeDicomFile(folder / "scout.dcm", scoutImage());
}

TEST(DicomStudy, ALocaliserInTheSeriesNoLongerStopsItsFolderOrItsFiles) {
    const ScratchDir dir;
    writeSeriesWithScout(dir.file("series"));
    const MedicalVolume folder = readMedicalVolume(dir.file("series"));
    EXPECT_EQ(folder.volume.dims(), glm::ivec3(3, 2, 4));
    EXPECT_FLOAT_EQ(folder.volume.spacing().z, 2.5f);
    ASSERT_EQ(folder.facts.series.size(), 2u);
    EXPECT_EQ(folder.facts.series[0].orientation, "axial");
    EXPECT_EQ(folder.facts.series[0].images, 4);
    EXPECT_EQ(folder.facts.series[1].orientation, "sagittal");
    EXPECT_EQ(folder.facts.series[1].stack, 1);

    const MedicalVolume axial = readMedicalVolume(dir.file("series/ax2.dcm"));
    EXPECT_EQ(axial.volume.dims(), glm::ivec3(3, 2, 4));
    const MedicalVolume scout = readMedicalVolume(dir.file("series/scout.dcm"));
    EXPECT_EQ(scout.volume.dims(), glm::ivec3(4, 4, 1));
    ASSERT_TRUE(scout.volume.patient());
    // Rows along P, columns along I: the normal P x I points to the patient's right, -L.
    EXPECT_EQ(scout.volume.patient()->axes[2], glm::dvec3(-1.0, 0.0, 0.0));
}

TEST(DicomStudy, SeriesUidColonStackOpensTheScout) {
    const ScratchDir dir;
    writeSeriesWithScout(dir.file("series"));
    MedicalReadOptions options;
    options.seriesUid = std::string(kSeries) + ":1";
    EXPECT_EQ(readMedicalVolume(dir.file("series"), options).volume.dims(), glm::ivec3(4, 4, 1));
    options.seriesUid = kSeries;  // a bare UID: its largest stack
    EXPECT_EQ(readMedicalVolume(dir.file("series"), options).volume.dims(), glm::ivec3(3, 2, 4));
}

// A DICOMDIR of PS3.10's media storage class (1.2.840.10008.1.3.10), holding no image.
std::string dicomDirBytes() {
    std::string meta;
    test::detail::putElement(meta, 0x0002, 0x0001, "OB", std::string("\0\1", 2));
    test::detail::putElement(meta, 0x0002, 0x0002, "UI", "1.2.840.10008.1.3.10");
    test::detail::putElement(meta, 0x0002, 0x0003, "UI", "1.2.826.0.1.3680043.2.1125.40");
    test::detail::putElement(meta, 0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1");
    std::string out(128, '\0');
    out += "DICM";
    std::string length;
    test::detail::putLittle(length, meta.size(), 4);
    test::detail::putElement(out, 0x0002, 0x0000, "UL", length);
    out += meta;
    test::detail::putElement(out, 0x0004, 0x1130, "CS", "STUDY");  // FileSetID
    return out;
}

TEST(DicomStudy, AStudyFolderWithSubfoldersAndADicomDirOpens) {
    const ScratchDir dir;
    writeSeriesWithScout(dir.file("study/SE1"));
    std::filesystem::create_directories(dir.file("study/SE2/deeper"));
    for (int i = 0; i < 6; ++i) {
        test::DicomImage image = axialImage(100 + i, 1.0 * i, 7);
        image.seriesUid = "1.2.826.0.1.3680043.2.1125.32";
        image.description = "six";
        test::writeDicomFile(dir.file("study/SE2/deeper/IM" + std::to_string(i)), image);
    }
    dir.write("study/DICOMDIR", dicomDirBytes());
    std::filesystem::create_symlink(dir.file("gone.dcm"), dir.file("study/SE2/broken-link"));
    const MedicalVolume study = readMedicalVolume(dir.file("study"));
    EXPECT_EQ(study.volume.dims(), glm::ivec3(3, 2, 6));  // the stack with the most images
    ASSERT_EQ(study.facts.series.size(), 3u);
    EXPECT_EQ(study.facts.series[0].description, "six");
    EXPECT_EQ(study.facts.series[1].images, 4);
    EXPECT_EQ(study.facts.series[2].images, 1);
    // A named file's folder is its own, not searched further.
    EXPECT_EQ(readMedicalVolume(dir.file("study/SE1/ax0.dcm")).facts.series.size(), 2u);
}

TEST(DicomStudy, AFolderWhoseOnlyFileIsADicomDirHasNoImages) {
    const ScratchDir dir;
    dir.write("DICOMDIR", dicomDirBytes());
    try {
        readMedicalVolume(dir.file(""));
        ADD_FAILURE() << "read";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("expected DICOM images, found none among 1 files"));
    }
}

// An image whose SpecificCharacterSet (CS, a 2-byte length) is headed VR OB: a reader trusting
// the VR takes the 2-byte length as OB's reserved bytes and "ISO_" as a 4-byte length of 1.6 GB.
std::string wrongVrFile(const test::DicomImage& image) {
    std::string bytes = test::dicomFile(image);
    const std::size_t dataSet = bytes.find(std::string("\x08\x00\x16\x00UI", 6));
    std::string wrong("\x08\x00\x05\x00OB", 6);
    test::detail::putLittle(wrong, 10, 2);
    wrong += "ISO_IR 100";
    return bytes.insert(dataSet, wrong);
}

TEST(DicomStudy, AFileWithAWrongExplicitVrNeitherStopsItsNeighbourNorTakesTheProgramDown) {
    const ScratchDir dir;
    test::writeDicomFile(dir.file("good.dcm"), axialImage(0, 0.0, 5));
    test::DicomImage other = axialImage(1, 0.0, 6);
    other.seriesUid = "1.2.826.0.1.3680043.2.1125.33";
    dir.write("wrong-vr.dcm", wrongVrFile(other));
    EXPECT_EQ(readMedicalVolume(dir.file("good.dcm")).volume.dims(), glm::ivec3(3, 2, 1));
    try {
        readMedicalVolume(dir.file("wrong-vr.dcm"));
        ADD_FAILURE() << "read";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("expected a DICOM image file"));
    }
}

TEST(DicomStudy, ASingleImageIsAsThickAsItsSpacingBetweenSlicesElseItsThickness) {
    const ScratchDir dir;
    test::DicomImage image = axialImage(0, 0.0, 1);
    image.sliceThickness = 3.0;
    test::writeDicomFile(dir.file("thick.dcm"), image);
    EXPECT_FLOAT_EQ(readMedicalVolume(dir.file("thick.dcm")).volume.spacing().z, 3.0f);
    std::filesystem::remove(dir.file("thick.dcm"));
    image.spacingBetweenSlices = 4.5;
    test::writeDicomFile(dir.file("spaced.dcm"), image);
    EXPECT_FLOAT_EQ(readMedicalVolume(dir.file("spaced.dcm")).volume.spacing().z, 4.5f);
}

}  // namespace
}  // namespace voxscope::core
