// DICOM header speed on a folder of 1000 small images (tests/common/dicom_writer.h), warm
// page cache:
//   NamedFileAmongThousand  readMedicalVolume(lone.dcm), a one-image series beside 1000 others
//   FolderScan              findDicomSeries(folder): every header, split into stacks
//   ItkSeriesFileNames      itk::GDCMSeriesFileNames on the same folder: its scan and the file
//                           names of the largest series, as ITK's DicomSeriesReadImageWrite2 does
// `dicom_scan_bench --write-folder DIR` writes the folder alone, for /usr/bin/time -v voxscope
// info.
#include <benchmark/benchmark.h>
#include <itkGDCMSeriesFileNames.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/io/medical/medical_reader.h"
#include "dicom_writer.h"

namespace {

constexpr int kImages = 1000;
constexpr int kSize = 64;

voxscope::test::DicomImage image(const std::string& series, int index, double z) {
    voxscope::test::DicomImage dicom;
    dicom.seriesUid = series;
    dicom.instanceUid = series + "." + std::to_string(index + 1);
    dicom.position = {-32.0, -32.0, z};
    dicom.columns = dicom.rows = kSize;
    dicom.pixels.assign(std::size_t(kSize) * kSize, std::uint16_t(index % 4096));
    return dicom;
}

void writeFolder(const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    for (int i = 0; i < kImages; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "IM%04d.dcm", i);
        voxscope::test::writeDicomFile(folder / name,
                                       image("1.2.826.0.1.3680043.2.1125.50", i, 0.5 * i));
    }
    voxscope::test::writeDicomFile(folder / "lone.dcm",
                                   image("1.2.826.0.1.3680043.2.1125.51", 0, 0.0));
}

const std::filesystem::path& folder() {
    static const std::filesystem::path path = [] {
        const auto made = std::filesystem::temp_directory_path() / "voxscope-dicom-scan-bench";
        if (!std::filesystem::exists(made / "lone.dcm")) {
            writeFolder(made);
        }
        return made;
    }();
    return path;
}

void NamedFileAmongThousand(benchmark::State& state) {
    const std::filesystem::path lone = folder() / "lone.dcm";
    for (auto _ : state) {
        benchmark::DoNotOptimize(voxscope::core::readMedicalVolume(lone));
    }
}
BENCHMARK(NamedFileAmongThousand)->Unit(benchmark::kMillisecond);

void FolderScan(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(voxscope::core::findDicomSeries(folder()));
    }
    state.counters["files_per_s"] =
        benchmark::Counter(double(kImages + 1), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(FolderScan)->Unit(benchmark::kMillisecond);

void ItkSeriesFileNames(benchmark::State& state) {
    for (auto _ : state) {
        auto names = itk::GDCMSeriesFileNames::New();
        names->SetGlobalWarningDisplay(false);
        names->SetDirectory(folder().string());
        const std::vector<std::string>& uids = names->GetSeriesUIDs();
        benchmark::DoNotOptimize(names->GetFileNames(uids.front()));
    }
    state.counters["files_per_s"] =
        benchmark::Counter(double(kImages + 1), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(ItkSeriesFileNames)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::string_view(argv[1]) == "--write-folder") {
        writeFolder(argv[2]);
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
