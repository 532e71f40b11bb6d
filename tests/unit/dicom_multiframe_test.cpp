// Multi-frame images placed by their own geometry (PS3.3): RT Dose's GridFrameOffsetVector,
// Enhanced CT's per-frame functional groups, NM's detector vectors; files written by hand.
#include <gtest/gtest.h>

#include "core/io/medical/medical_reader.h"
#include "dicom_writer.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using voxscope::test::ScratchDir;

// A 3x2 image of `frames` frames, frame k's pixels all k, at (-10, -20, 30) axial.
test::DicomImage multiFrame(int frames) {
    test::DicomImage image;
    image.position = {-10.0, -20.0, 30.0};
    image.columns = 3;
    image.rows = 2;
    image.frames = frames;
    for (int k = 0; k < frames; ++k) {
        image.pixels.insert(image.pixels.end(), 6, std::uint16_t(k));
    }
    return image;
}

MedicalVolume readImage(const test::DicomImage& image) {
    const ScratchDir dir;
    test::writeDicomFile(dir.file("image.dcm"), image);
    return readMedicalVolume(dir.file("image.dcm"));
}

test::DicomImage rtDose(std::vector<double> offsets) {
    test::DicomImage dose = multiFrame(int(offsets.size()));
    dose.modality = "RTDOSE";
    dose.sopClass = "1.2.840.10008.5.1.4.1.1.481.2";
    dose.gridFrameOffsets = std::move(offsets);
    return dose;
}

TEST(DicomMultiFrame, RtDoseFramesLieGridFrameOffsetsApart) {
    std::vector<double> offsets;
    for (int k = 0; k < 15; ++k) {
        offsets.push_back(5.0 * k);  // relative: the first is 0
    }
    const MedicalVolume read = readImage(rtDose(offsets));
    EXPECT_EQ(read.volume.dims(), glm::ivec3(3, 2, 15));
    EXPECT_FLOAT_EQ(read.volume.spacing().z, 5.0f);
    ASSERT_TRUE(read.volume.patient());
    EXPECT_EQ(read.volume.patient()->origin, glm::dvec3(-10.0, -20.0, 30.0));
    EXPECT_EQ(read.volume.patient()->axes[2], glm::dvec3(0.0, 0.0, 1.0));
    EXPECT_EQ(read.volume.at(0, 0, 14), read.volume.at(0, 0, 0) + 14);  // frames in file order
}

TEST(DicomMultiFrame, RtDoseOffsetsAsZCoordinatesOrDecreasingKeepTheFramesInFileOrder) {
    // The older form: the first value is the first frame's z (30), not 0.
    const MedicalVolume absolute = readImage(rtDose({30.0, 32.5, 35.0, 37.5}));
    EXPECT_FLOAT_EQ(absolute.volume.spacing().z, 2.5f);
    ASSERT_TRUE(absolute.volume.patient());
    EXPECT_EQ(absolute.volume.patient()->axes[2], glm::dvec3(0.0, 0.0, 1.0));
    // Frames towards the feet: the third axis runs against the normal, spacing stays positive.
    const MedicalVolume down = readImage(rtDose({0.0, -3.0, -6.0}));
    EXPECT_FLOAT_EQ(down.volume.spacing().z, 3.0f);
    ASSERT_TRUE(down.volume.patient());
    EXPECT_EQ(down.volume.patient()->axes[2], glm::dvec3(0.0, 0.0, -1.0));
    EXPECT_EQ(down.volume.patient()->origin.z, 30.0);
}

TEST(DicomMultiFrame, EnhancedCtFramesLieAtTheirPlanePositions) {
    test::DicomImage enhanced = multiFrame(4);
    enhanced.sopClass = "1.2.840.10008.5.1.4.1.1.2.1";
    enhanced.columnSpacing = 0.5;
    enhanced.rowSpacing = 0.75;
    // Coronal frames: rows along L, columns towards the feet, stacked towards posterior.
    enhanced.columnDirection = {0.0, 0.0, -1.0};
    for (int k = 0; k < 4; ++k) {
        enhanced.framePositions.push_back({-10.0, 40.0 + 2.5 * k, 30.0});
    }
    const MedicalVolume read = readImage(enhanced);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(3, 2, 4));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(0.5f, 0.75f, 2.5f));
    ASSERT_TRUE(read.volume.patient());
    EXPECT_EQ(read.volume.patient()->origin, glm::dvec3(-10.0, 40.0, 30.0));
    EXPECT_EQ(read.volume.patient()->axes[1], glm::dvec3(0.0, 0.0, -1.0));
    EXPECT_EQ(read.volume.patient()->axes[2], glm::dvec3(0.0, 1.0, 0.0));  // L x I = P
    ASSERT_EQ(read.facts.series.size(), 1u);
    EXPECT_EQ(read.facts.series[0].orientation, "coronal");
}

TEST(DicomMultiFrame, NmFramesLieSpacingBetweenSlicesApartFromTheDetectorPosition) {
    test::DicomImage nm = multiFrame(3);
    nm.modality = "NM";
    nm.sopClass = "1.2.840.10008.5.1.4.1.1.20";
    nm.spacingBetweenSlices = 4.0;
    nm.detectorGeometry = true;
    const MedicalVolume read = readImage(nm);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(3, 2, 3));
    EXPECT_FLOAT_EQ(read.volume.spacing().z, 4.0f);
    ASSERT_TRUE(read.volume.patient());
    EXPECT_EQ(read.volume.patient()->origin, glm::dvec3(-10.0, -20.0, 30.0));
}

}  // namespace
}  // namespace voxscope::core
