// The medical readers run in voxscope-read (core/io/isolated_reader.h): a file that makes GDCM
// abort is a one-line refusal and the test process lives on; what comes back through the pipe
// equals the in-process read voxel for voxel, with the same geometry, units and facts.
#include "core/io/isolated_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "aborting_dicom.h"
#include "cli_run.h"
#include "core/base/progress.h"
#include "core/io/medical/medical_reader.h"
#include "core/io/volume_source.h"
#include "dicom_writer.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using testing::HasSubstr;
using testing::StartsWith;
using voxscope::test::ScratchDir;

void expectSameSeries(const std::vector<SeriesSummary>& a, const std::vector<SeriesSummary>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].uid, b[i].uid);
        EXPECT_EQ(a[i].description, b[i].description);
        EXPECT_EQ(a[i].modality, b[i].modality);
        EXPECT_EQ(a[i].images, b[i].images);
        EXPECT_EQ(a[i].columns, b[i].columns);
        EXPECT_EQ(a[i].rows, b[i].rows);
    }
}

void expectSameRead(const MedicalVolume& isolated, const MedicalVolume& inProcess) {
    const Volume& a = isolated.volume;
    const Volume& b = inProcess.volume;
    ASSERT_EQ(a.dims(), b.dims());
    ASSERT_EQ(a.type(), b.type());
    EXPECT_EQ(a.spacing(), b.spacing());
    EXPECT_EQ(a.units(), b.units());
    EXPECT_EQ(a.valueRange().min, b.valueRange().min);
    EXPECT_EQ(a.valueRange().max, b.valueRange().max);
    EXPECT_EQ(a.noData(), b.noData());
    EXPECT_EQ(a.noDataVoxels(), b.noDataVoxels());
    ASSERT_EQ(a.patient().has_value(), b.patient().has_value());
    if (a.patient()) {
        EXPECT_EQ(a.patient()->origin, b.patient()->origin);
        EXPECT_EQ(a.patient()->axes, b.patient()->axes);
    }
    ASSERT_EQ(a.byteCount(), b.byteCount());
    EXPECT_EQ(std::memcmp(a.bytes().data(), b.bytes().data(), a.byteCount()), 0);
    EXPECT_EQ(isolated.facts.format, inProcess.facts.format);
    EXPECT_EQ(isolated.facts.voxelType, inProcess.facts.voxelType);
    EXPECT_EQ(isolated.facts.precision, inProcess.facts.precision);
    EXPECT_EQ(isolated.facts.notes, inProcess.facts.notes);
    expectSameSeries(isolated.facts.series, inProcess.facts.series);
}

std::string refusalOf(const std::function<void()>& read) {
    try {
        read();
    } catch (const LoadCancelled&) {
        ADD_FAILURE() << "cancelled instead of refused";
    } catch (const InputError& error) {
        return error.what();
    }
    ADD_FAILURE() << "read, but should have been refused";
    return {};
}

// Three oblique 3x2 images, 16-bit signed with a rescale, and a description that is not UTF-8
// (Latin-1 'e' acute), which the pipe must carry byte for byte.
void writeObliqueSeries(const ScratchDir& dir) {
    for (int z = 0; z < 3; ++z) {
        voxscope::test::DicomImage image;
        image.instanceUid += "." + std::to_string(z);
        image.description = "s\xe9rie oblique";
        image.rowDirection = {0.8, 0.6, 0.0};
        image.columnDirection = {-0.6, 0.8, 0.0};
        image.position = glm::dvec3(10.0, -20.0, 30.0) + glm::dvec3(0.0, 0.0, 2.5 * z);
        image.columnSpacing = 0.5;
        image.rowSpacing = 0.75;
        image.isSigned = true;
        image.intercept = -1024.0;
        image.slope = 2.0;
        image.columns = 3;
        image.rows = 2;
        for (int i = 0; i < 6; ++i) {
            image.pixels.push_back(std::uint16_t(std::int16_t(100 * z - 7 * i)));
        }
        voxscope::test::writeDicomFile(dir.file("slice" + std::to_string(z) + ".dcm"), image);
    }
}

TEST(IsolatedReader, FileThatMakesGdcmAbortKillsAnInProcessRead) {
    // The premise of the tests below: read in this process, the file ends it with GDCM's assert.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const ScratchDir dir;
    const auto path = dir.write("dose.dcm", voxscope::test::rtDoseWithoutNumberOfFrames());
    EXPECT_DEATH(readMedicalVolume(path), "Assertion");
}

TEST(IsolatedReader, FileThatMakesGdcmAbortIsAOneLineRefusal) {
    const ScratchDir dir;
    const auto path = dir.write("dose.dcm", voxscope::test::rtDoseWithoutNumberOfFrames());
    const std::string message = refusalOf([&] { readMedicalVolumeIsolated(path); });
    EXPECT_THAT(message, StartsWith(path.string() + ": expected a file the DICOM library (GDCM) "
                                                    "can read, found one that made it abort "
                                                    "(SIGABRT): Assertion `"));
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    // What the CLI and the application call: the same refusal.
    EXPECT_EQ(refusalOf([&] { openVolume(path.string()); }), message);
}

TEST(IsolatedReader, CliExitsOneWithOneLineOnAFileThatMakesGdcmAbort) {
    const ScratchDir dir;
    const auto path = dir.write("dose.dcm", voxscope::test::rtDoseWithoutNumberOfFrames());
    const auto result = voxscope::test::runCommandLine({"info", path.string()});
    EXPECT_EQ(result.status, 1);
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_THAT(result.err,
                StartsWith("voxscope: " + path.string() + ": expected a file the DICOM library"));
    EXPECT_THAT(result.err, HasSubstr("abort (SIGABRT)"));
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

TEST(IsolatedReader, RefusalOfTheReaderComesBackWordForWord) {
    const ScratchDir dir;
    const auto path = dir.write("short.nrrd",
                                "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 4 4 4\n"
                                "endian: little\nencoding: raw\n\n" +
                                    std::string(100, '\x01'));
    const std::string inProcess = refusalOf([&] { readMedicalVolume(path); });
    EXPECT_THAT(inProcess, HasSubstr(path.string()));
    EXPECT_EQ(refusalOf([&] { readMedicalVolumeIsolated(path); }), inProcess);
    const auto missing = dir.file("missing.nii");
    EXPECT_EQ(refusalOf([&] { readMedicalVolumeIsolated(missing); }),
              refusalOf([&] { readMedicalVolume(missing); }));
}

TEST(IsolatedReader, DicomSeriesEqualsTheInProcessRead) {
    const ScratchDir dir;
    writeObliqueSeries(dir);
    const MedicalVolume isolated = readMedicalVolumeIsolated(dir.file(""));
    EXPECT_EQ(isolated.volume.dims(), glm::ivec3(3, 2, 3));
    EXPECT_EQ(isolated.facts.series.at(0).description, "s\xe9rie oblique");
    expectSameRead(isolated, readMedicalVolume(dir.file("")));
}

TEST(IsolatedReader, FolderScanEqualsTheInProcessScan) {
    const ScratchDir dir;
    writeObliqueSeries(dir);
    voxscope::test::DicomImage other;
    other.seriesUid += ".2";
    other.modality = "MR";
    other.description = "another";
    other.columns = 1;
    other.rows = 1;
    other.pixels = {7};
    voxscope::test::writeDicomFile(dir.file("other.dcm"), other);
    const std::vector<SeriesSummary> isolated = findDicomSeriesIsolated(dir.file(""));
    ASSERT_EQ(isolated.size(), 2u);
    EXPECT_EQ(isolated[0].images, 3);
    EXPECT_EQ(isolated[1].modality, "MR");
    expectSameSeries(isolated, findDicomSeries(dir.file("")));
}

TEST(IsolatedReader, NrrdEqualsTheInProcessRead) {
    const ScratchDir dir;
    std::string voxels;
    for (int i = 0; i < 2 * 3 * 4; ++i) {
        const std::int16_t value = std::int16_t(1000 - 97 * i);
        voxels.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    const auto path = dir.write(
        "oblique.nrrd",
        "NRRD0004\ntype: int16\ndimension: 3\nspace: left-posterior-superior\nsizes: 2 3 4\n"
        "space directions: (0,1.5,0) (-2,0,0) (0,0,0.25)\nspace origin: (1,-2,3.5)\n"
        "endian: little\nencoding: raw\n\n" +
            voxels);
    const MedicalVolume isolated = readMedicalVolumeIsolated(path);
    EXPECT_EQ(isolated.volume.spacing(), glm::vec3(1.5f, 2.0f, 0.25f));
    EXPECT_EQ(isolated.volume.units().value(isolated.volume.at(1, 0, 0)), 903.0);
    expectSameRead(isolated, readMedicalVolume(path));
}

TEST(IsolatedReader, EveryFileOfTheFormatsFolderEqualsTheInProcessRead) {
    const auto formats = voxscope::test::realDataFile("formats");
    VOXSCOPE_REQUIRE_DATA(formats);
    const char* names[] = {
        "nifti/standard.nii.gz",       "nifti/example4d.nii.gz",     "nifti/example_nifti2.nii.gz",
        "nifti/functional.nii",        "nrrd/walnut16-oblique.nrrd", "nrrd/brainsmall.nhdr",
        "metaimage/cthead-signed.mhd", "dicom/single/CT_small.dcm",  "dicom/mr-oblique"};
    for (const char* name : names) {
        SCOPED_TRACE(name);
        expectSameRead(readMedicalVolumeIsolated(formats / name),
                       readMedicalVolume(formats / name));
    }
}

TEST(IsolatedReader, ProgressComesFromTheChildAndACancelStopsIt) {
    const ScratchDir dir;
    writeObliqueSeries(dir);
    std::vector<double> fractions;
    MedicalReadOptions options;
    options.progress = [&](double fraction) {
        if (fractions.empty() || fractions.back() != fraction) {
            fractions.push_back(fraction);  // the same fraction again is the wait for the next
        }
        return true;
    };
    readMedicalVolumeIsolated(dir.file(""), options);
    EXPECT_EQ(fractions, (std::vector<double>{0.0, 1.0 / 3.0, 2.0 / 3.0}));
    int calls = 0;
    options.progress = [&](double) { return ++calls < 2; };
    EXPECT_THROW(readMedicalVolumeIsolated(dir.file(""), options), LoadCancelled);
    EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace voxscope::core
