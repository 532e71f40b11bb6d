// Voxscope's DICOM series reader against ITK's plain ImageSeriesReader on the same files (issue
// 15). One mode a process, so that each reader's peak memory is its own (scripts/
// dicom_load_compare.sh runs them under /usr/bin/time -v and hyperfine):
//   --write-ct300 DIR  writes a 300-image 512x512 CT series (tests/common/dicom_writer.h)
//   --itk DIR          itk::ImageSeriesReader<itk::Image<short, 3>> + GDCMImageIO +
//                      GDCMSeriesFileNames, as in ITK's example DicomSeriesReadImageWrite2
//   --voxscope DIR     voxscope::core::readMedicalVolume
//   --voxscope-isolated DIR  voxscope::core::readMedicalVolumeIsolated: the same read in the
//                      voxscope-read child process, the voxels back through a pipe (as the
//                      application and the CLI read). Both voxscope modes take any medical file.
// The reading modes print one line of JSON: {"reader":..,"ms":..,"dims":[x,y,z]}, ms from the
// call to the volume in memory (the folder's scan included, the process's start not).
// A tool, not part of the application: it links ITK itself, which the app leaves to
// voxscope_medical_io.
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageSeriesReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/isolated_reader.h"
#include "core/io/medical/medical_reader.h"
#include "dicom_writer.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kSize = 512;
constexpr int kImages = 300;
constexpr double kIntercept = -1024.0;  // stored = HU + 1024, unsigned, as most CT scanners do

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void printResult(const char* reader, double ms, long x, long y, long z) {
    std::printf("{\"reader\":\"%s\",\"ms\":%.1f,\"dims\":[%ld,%ld,%ld]}\n", reader, ms, x, y, z);
}

bool inEllipse(double x, double y, double cx, double cy, double rx, double ry) {
    const double dx = (x - cx) / rx;
    const double dy = (y - cy) / ry;
    return dx * dx + dy * dy <= 1.0;
}

// A phantom-like body in Hounsfield units: air around a 0.5 mm-pixel trunk whose outline
// changes along z, a fat layer, soft tissue with noise, two lungs, a vertebra with a dense
// cortex, and a contrast-filled vessel; -1000..2000 HU.
double phantomHu(int column, int row, int image, std::minstd_rand& noise) {
    const double x = column - kSize / 2.0;
    const double y = row - kSize / 2.0;
    const double t = double(image) / (kImages - 1);
    const double bodyX = 200.0 + 25.0 * std::sin(3.0 * t);
    const double bodyY = 140.0 + 15.0 * std::cos(2.0 * t);
    const double jitter = double(int(noise() % 41) - 20);  // +-20 HU quantum noise
    if (!inEllipse(x, y, 0, 0, bodyX, bodyY)) {
        return -1000.0;
    }
    if (!inEllipse(x, y, 0, 0, bodyX - 12, bodyY - 12)) {
        return -100.0 + jitter;  // subcutaneous fat
    }
    const double lungY = 90.0 * (1.0 - 0.5 * t);  // the lungs shrink towards the abdomen
    if (lungY > 10 &&
        (inEllipse(x, y, -85, -15, 60, lungY) || inEllipse(x, y, 85, -15, 60, lungY))) {
        return -850.0 + 2 * jitter;
    }
    if (inEllipse(x, y, 0, 95, 28, 24)) {
        return inEllipse(x, y, 0, 95, 22, 18) ? 300.0 + jitter : 1500.0 + 5 * jitter;  // vertebra
    }
    if (inEllipse(x, y, 20, 55, 10, 10)) {
        return 2000.0;  // contrast in the aorta, at the top of the range
    }
    return 40.0 + jitter;  // soft tissue
}

int writeCt300(const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    std::vector<int> order(kImages);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(15));  // names not in slice order
    std::minstd_rand noise(1);
    for (int image = 0; image < kImages; ++image) {
        voxscope::test::DicomImage dicom;
        dicom.seriesUid = "1.2.826.0.1.3680043.2.1125.15.300";
        dicom.instanceUid = "1.2.826.0.1.3680043.2.1125.15.300." + std::to_string(image + 1);
        dicom.modality = "CT";
        dicom.description = "CT300 phantom";
        dicom.position = {-127.75, -127.75, double(image)};  // 1 mm steps in z
        dicom.rowSpacing = dicom.columnSpacing = 0.5;
        dicom.sliceThickness = 1.0;
        dicom.intercept = kIntercept;
        dicom.columns = dicom.rows = kSize;
        dicom.pixels.resize(std::size_t(kSize) * kSize);
        for (int row = 0; row < kSize; ++row) {
            for (int column = 0; column < kSize; ++column) {
                const double hu = std::clamp(phantomHu(column, row, image, noise), -1000.0, 2000.0);
                dicom.pixels[std::size_t(row) * kSize + std::size_t(column)] =
                    std::uint16_t(std::lround(hu - kIntercept));
            }
        }
        char name[32];
        std::snprintf(name, sizeof name, "IM%04d.dcm", order[std::size_t(image)]);
        voxscope::test::writeDicomFile(folder / name, dicom);
    }
    std::printf("{\"wrote\":\"%s\",\"images\":%d}\n", folder.string().c_str(), kImages);
    return 0;
}

int readWithItk(const std::string& folder) {
    const Clock::time_point start = Clock::now();
    using ImageType = itk::Image<short, 3>;
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(true);
    names->AddSeriesRestriction("0008|0021");
    names->SetGlobalWarningDisplay(false);
    names->SetDirectory(folder);
    const std::vector<std::string>& uids = names->GetSeriesUIDs();
    if (uids.empty()) {
        std::fprintf(stderr, "no DICOM series in %s\n", folder.c_str());
        return 1;
    }
    auto reader = itk::ImageSeriesReader<ImageType>::New();
    reader->SetImageIO(itk::GDCMImageIO::New());
    reader->SetFileNames(names->GetFileNames(uids.front()));
    reader->Update();
    const ImageType::SizeType size = reader->GetOutput()->GetLargestPossibleRegion().GetSize();
    const double ms = millisecondsSince(start);
    printResult("itk", ms, long(size[0]), long(size[1]), long(size[2]));
    return 0;
}

int readWithVoxscope(const std::string& folder, bool isolated) {
    const Clock::time_point start = Clock::now();
    const voxscope::core::MedicalVolume medical =
        isolated ? voxscope::core::readMedicalVolumeIsolated(folder)
                 : voxscope::core::readMedicalVolume(folder);
    const glm::ivec3 dims = medical.volume.dims();
    const double ms = millisecondsSince(start);
    printResult(isolated ? "voxscope-isolated" : "voxscope", ms, dims.x, dims.y, dims.z);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr,
                     "usage: %s --write-ct300 DIR | --itk DIR | --voxscope DIR | "
                     "--voxscope-isolated DIR\n",
                     argv[0]);
        return 2;
    }
    const std::string_view mode = argv[1];
    try {
        if (mode == "--write-ct300") {
            return writeCt300(argv[2]);
        }
        if (mode == "--itk") {
            return readWithItk(argv[2]);
        }
        if (mode == "--voxscope" || mode == "--voxscope-isolated") {
            return readWithVoxscope(argv[2], mode == "--voxscope-isolated");
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "unknown mode %s\n", argv[1]);
    return 2;
}
