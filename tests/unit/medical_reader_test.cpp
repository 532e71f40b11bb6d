// The medical readers on the real files of ../shared/data/formats, against what ITK 5.2 reports
// for each (formats/README.md). Each test skips when the folder is absent.
#include "core/io/medical/medical_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/io/raw_loader.h"
#include "test_files.h"
#include "volume_values.h"

namespace voxscope::core {
namespace {

using voxscope::test::dataValues;
using voxscope::test::realDataFile;

std::filesystem::path formatsFile(std::string_view name) { return realDataFile("formats") / name; }

// ITK prints a direction matrix by rows; row r holds the r-th LPS coordinate of each axis.
void expectDirectionRows(const Volume& volume, const glm::dmat3& rows, double tolerance) {
    ASSERT_TRUE(volume.patient().has_value());
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(volume.patient()->axes[c][r], rows[r][c], tolerance)
                << "direction row " << r << " column " << c;
        }
    }
}

void expectOrigin(const Volume& volume, glm::dvec3 origin, double tolerance) {
    ASSERT_TRUE(volume.patient().has_value());
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(volume.patient()->origin[a], origin[a], tolerance) << "origin " << a;
    }
}

double dataMin(const Volume& volume) { return volume.units().value(volume.valueRange().min); }
double dataMax(const Volume& volume) { return volume.units().value(volume.valueRange().max); }

TEST(MedicalFormats, ObliqueGzipNrrd) {
    const auto path = formatsFile("nrrd/walnut16-oblique.nrrd");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.facts.format, "nrrd");
    EXPECT_EQ(read.facts.voxelType, "uint16");
    EXPECT_EQ(read.volume.dims(), glm::ivec3(128, 96, 114));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(1.0f));
    // Rows (0.866,-0.5,0) (0.5,0.866,0) (0,0,1): 30 degrees about z.
    expectDirectionRows(read.volume, {{0.866, -0.5, 0}, {0.5, 0.866, 0}, {0, 0, 1}}, 1e-3);
    expectOrigin(read.volume, {10, -20, 5}, 1e-9);
    EXPECT_EQ(read.volume.units(), DataUnits{});  // uint16 is stored as it is
}

TEST(MedicalFormats, DetachedNrrdAndCompressedMetaImageOfOneVolumeAgree) {
    const auto nhdr = formatsFile("nrrd/brainsmall.nhdr");
    const auto mha = formatsFile("metaimage/brainsmall.mha");
    VOXSCOPE_REQUIRE_DATA(nhdr);
    VOXSCOPE_REQUIRE_DATA(mha);
    const MedicalVolume nrrd = readMedicalVolume(nhdr);
    const MedicalVolume meta = readMedicalVolume(mha);
    EXPECT_EQ(meta.facts.format, "metaimage");
    for (const MedicalVolume* read : {&nrrd, &meta}) {
        EXPECT_EQ(read->volume.dims(), glm::ivec3(128, 128, 84));
        EXPECT_EQ(read->volume.spacing(), glm::vec3(1.0f, 1.0f, 1.5f));
        expectOrigin(read->volume, {-64, -64, -63}, 1e-9);
        expectDirectionRows(read->volume, glm::dmat3(1.0), 1e-12);
        EXPECT_EQ(read->volume.type(), VoxelType::UInt8);
    }
    EXPECT_TRUE(std::ranges::equal(nrrd.volume.voxels8(), meta.volume.voxels8()));
}

TEST(MedicalFormats, SignedCompressedMetaImageIsTheRawFileLess1024) {
    const auto path = formatsFile("metaimage/cthead-signed.mhd");
    const auto rawPath = realDataFile("cthead16.raw");
    VOXSCOPE_REQUIRE_DATA(path);
    VOXSCOPE_REQUIRE_DATA(rawPath);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.facts.voxelType, "int16");
    EXPECT_EQ(read.volume.dims(), glm::ivec3(256, 256, 113));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(1.0f, 1.0f, 2.0f));
    EXPECT_EQ(dataMin(read.volume), -1024.0);
    EXPECT_EQ(dataMax(read.volume), 2248.0);
    // Stored shifted by the minimum: an exact map, and the raw file's own voxels.
    EXPECT_EQ(read.volume.units(), (DataUnits{-1024.0, 1.0}));
    EXPECT_TRUE(read.facts.precision.empty());
    const Volume raw = loadRaw(rawPath);
    EXPECT_TRUE(std::ranges::equal(read.volume.voxels16(), raw.voxels16()));
}

TEST(MedicalFormats, MetaImageWithDetachedData) {
    const auto path = formatsFile("metaimage/BrainProtonDensity3Slices.mha");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(181, 217, 3));
    EXPECT_EQ(read.facts.voxelType, "uint8");
}

TEST(MedicalFormats, NiftiWithPermutedAxes) {
    const auto path = formatsFile("nifti/KmeansTest_T1UCharRaw.nii.gz");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.facts.format, "nifti");
    EXPECT_EQ(read.volume.dims(), glm::ivec3(128, 128, 62));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(2.0f, 2.0f, 3.0f));
    expectDirectionRows(read.volume, {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, 1e-6);
}

TEST(MedicalFormats, NiftiLabelVolume) {
    const auto path = formatsFile("nifti/KmeansTest_T1RawSkullStrip.nii.gz");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(128, 128, 62));
    EXPECT_EQ(dataMin(read.volume), 0.0);
    EXPECT_EQ(dataMax(read.volume), 6.0);
}

TEST(MedicalFormats, NiftiSlopeAndInterceptGiveDataUnits) {
    const auto path = formatsFile("nifti/functional.nii");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(17, 21, 3));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(4.0f, 4.0f, 8.0f));
    EXPECT_NEAR(dataMin(read.volume), 762.5, 0.05);
    EXPECT_NEAR(dataMax(read.volume), 5538.1, 0.05);
    EXPECT_NEAR(read.volume.units().scale, 0.0754, 1e-4);  // scl_slope: int16 kept exact
    EXPECT_TRUE(read.facts.precision.empty());
}

TEST(MedicalFormats, FourDimensionalNiftiShowsItsFirstVolumeAndSaysSo) {
    const auto path = formatsFile("nifti/example4d.nii.gz");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(128, 96, 24));
    EXPECT_NEAR(read.volume.spacing().z, 2.2f, 1e-5f);
    ASSERT_EQ(read.facts.notes.size(), 1u);
    EXPECT_EQ(read.facts.notes[0], "4D file: the first of its 2 volumes is shown");
}

TEST(MedicalFormats, NiftiTwoIsReadThroughLibnifti2) {
    const auto path = formatsFile("nifti/example_nifti2.nii.gz");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(32, 20, 12));  // nibabel's example: 32x20x12x2
    EXPECT_NE(std::ranges::find(read.facts.notes, "NIfTI-2 header"), read.facts.notes.end());
}

TEST(MedicalFormats, NiftiStandardWithFlippedAxes) {
    const auto path = formatsFile("nifti/standard.nii.gz");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(4, 5, 7));
    EXPECT_EQ(read.volume.spacing(), glm::vec3(1.0f, 3.0f, 2.0f));
    expectDirectionRows(read.volume, {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}, 1e-9);
}

TEST(MedicalFormats, DicomSeriesOfSingleSlices) {
    const auto path = formatsFile("dicom/mr-b0dwi");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.facts.format, "dicom");
    EXPECT_EQ(read.facts.voxelType, "uint16");
    EXPECT_EQ(read.volume.dims(), glm::ivec3(150, 152, 81));
    EXPECT_NEAR(read.volume.spacing().x, 1.5f, 1e-5f);
    EXPECT_NEAR(read.volume.spacing().z, 1.5f, 1e-3f);
    // Slightly oblique: the slice axis within 4 degrees of superior, not exactly on it.
    ASSERT_TRUE(read.volume.patient());
    EXPECT_GT(read.volume.patient()->axes[2].z, 0.997);
    EXPECT_LT(read.volume.patient()->axes[2].z, 0.9999);
    ASSERT_EQ(read.facts.series.size(), 1u);
    EXPECT_EQ(read.facts.series[0].images, 81);
    EXPECT_EQ(read.facts.series[0].modality, "MR");
}

TEST(MedicalFormats, DicomObliqueSeries) {
    const auto path = formatsFile("dicom/mr-oblique");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(64, 64, 35));
    EXPECT_NEAR(read.volume.spacing().x, 3.25f, 1e-5f);
    EXPECT_NEAR(read.volume.spacing().y, 3.25f, 1e-5f);
    EXPECT_NEAR(read.volume.spacing().z, 3.6f, 1e-3f);
    // About 6.2 degrees about x: cos 0.994, sin 0.108.
    expectDirectionRows(read.volume, {{1, 0, 0}, {0, 0.994, 0.108}, {0, -0.108, 0.994}}, 1e-3);
}

TEST(MedicalFormats, DicomFileOpensItsSeries) {
    const auto folder = formatsFile("dicom/mr-oblique");
    VOXSCOPE_REQUIRE_DATA(folder);
    const MedicalVolume read = readMedicalVolume(folder / "017.dcm");
    EXPECT_EQ(read.volume.dims(), glm::ivec3(64, 64, 35));
}

TEST(MedicalFormats, DicomCtInHounsfieldUnits) {
    const auto path = formatsFile("dicom/single/CT_small.dcm");
    VOXSCOPE_REQUIRE_DATA(path);
    const MedicalVolume read = readMedicalVolume(path);
    EXPECT_EQ(read.volume.dims(), glm::ivec3(128, 128, 1));
    EXPECT_EQ(read.facts.voxelType, "int16");
    EXPECT_EQ(dataMin(read.volume), -896.0);
    EXPECT_EQ(dataMax(read.volume), 1167.0);
}

TEST(MedicalFormats, SixEncodingsOfOneDicomSliceGiveIdenticalVoxels) {
    const auto first = formatsFile("dicom/single/MR_small.dcm");
    VOXSCOPE_REQUIRE_DATA(first);
    const MedicalVolume reference = readMedicalVolume(first);
    EXPECT_EQ(reference.volume.dims(), glm::ivec3(64, 64, 1));
    EXPECT_EQ(dataMin(reference.volume), 127.0);
    EXPECT_EQ(dataMax(reference.volume), 2145.0);
    for (const char* name : {"MR_small_implicit.dcm", "MR_small_bigendian.dcm", "MR_small_RLE.dcm",
                             "MR_small_jpeg_ls_lossless.dcm", "MR_small_jp2klossless.dcm"}) {
        const MedicalVolume other = readMedicalVolume(formatsFile("dicom/single") / name);
        EXPECT_EQ(dataValues(other.volume), dataValues(reference.volume)) << name;
    }
}

TEST(MedicalFormats, SliceOrderComesFromPositionsNotFileNames) {
    const auto folder = formatsFile("dicom/mr-oblique");
    VOXSCOPE_REQUIRE_DATA(folder);
    const voxscope::test::ScratchDir scratch;
    // The files renamed in reverse: a reader going by name would stack them upside down.
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        files.push_back(entry.path());
    }
    std::ranges::sort(files);
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::string name = std::to_string(900 - i);
        name.append(".dcm");
        std::filesystem::copy_file(files[i], scratch.file(name));
    }
    const MedicalVolume original = readMedicalVolume(folder);
    const MedicalVolume renamed = readMedicalVolume(scratch.file(""));
    EXPECT_TRUE(std::ranges::equal(original.volume.voxels16(), renamed.volume.voxels16()));
    expectOrigin(renamed.volume, original.volume.patient()->origin, 1e-9);
}

TEST(MedicalFormats, FormatByExtensionOrFolder) {
    EXPECT_EQ(medicalFormatOf("a/b.NRRD"), "nrrd");
    EXPECT_EQ(medicalFormatOf("b.nhdr"), "nrrd");
    EXPECT_EQ(medicalFormatOf("b.mha"), "metaimage");
    EXPECT_EQ(medicalFormatOf("b.mhd"), "metaimage");
    EXPECT_EQ(medicalFormatOf("b.nii"), "nifti");
    EXPECT_EQ(medicalFormatOf("b.nii.gz"), "nifti");
    EXPECT_EQ(medicalFormatOf("b.dcm"), "dicom");
    EXPECT_EQ(medicalFormatOf(testing::TempDir()), "dicom");
    EXPECT_EQ(medicalFormatOf("no-such-file.raw"), "");
}

}  // namespace
}  // namespace voxscope::core
