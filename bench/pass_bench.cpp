// Whole-volume passes in voxels a second, each against a plain memcpy of the same bytes on the
// same machine (memoryCopy): the memory-bandwidth ceiling a streaming pass should approach.
// pancreas16 (70 MB) from ../shared/data, so the bytes never fit in a cache; skipped when absent.
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "core/io/raw_loader.h"
#include "core/volume/downsample.h"
#include "core/volume/histogram.h"
#include "core/volume/volume_scan.h"

namespace {

using namespace voxscope::core;

const std::filesystem::path kPancreas = std::filesystem::path(VOXSCOPE_DATA_DIR) / "pancreas16.raw";

std::unique_ptr<Volume> loadOrSkip(benchmark::State& state) {
    if (!std::filesystem::exists(kPancreas)) {
        state.SkipWithError(("real data not found: " + kPancreas.string()).c_str());
        return nullptr;
    }
    return std::make_unique<Volume>(loadRaw(kPancreas));
}

void countVoxels(benchmark::State& state, const Volume& volume) {
    state.SetItemsProcessed(std::int64_t(state.iterations() * volume.voxelCount()));
    state.SetBytesProcessed(std::int64_t(state.iterations() * volume.byteCount()));
}

// The ceiling: the volume's bytes copied into a buffer that stays mapped (no page faults).
void memoryCopy(benchmark::State& state) {
    const auto volume = loadOrSkip(state);
    if (!volume) {
        return;
    }
    const auto copy = std::make_unique_for_overwrite<std::byte[]>(volume->byteCount());
    std::memcpy(copy.get(), volume->bytes().data(), volume->byteCount());
    for (auto _ : state) {
        std::memcpy(copy.get(), volume->bytes().data(), volume->byteCount());
        benchmark::DoNotOptimize(copy.get());
        benchmark::ClobberMemory();
    }
    countVoxels(state, *volume);
}

// The one pass after a load: counts per value, value range, brick and cell-block ranges.
void scanPass(benchmark::State& state) {
    const auto volume = loadOrSkip(state);
    if (!volume) {
        return;
    }
    for (auto _ : state) {
        const VolumeScan scan = scanVolume(*volume);
        benchmark::DoNotOptimize(scan.brickRanges.data());
    }
    countVoxels(state, *volume);
}

// The whole load: the file read into the volume's fresh buffer, then the scan.
void loadPass(benchmark::State& state) {
    const auto volume = loadOrSkip(state);
    if (!volume) {
        return;
    }
    for (auto _ : state) {
        const Volume loaded = loadRaw(kPancreas);
        benchmark::DoNotOptimize(loaded.valueRange());
    }
    countVoxels(state, *volume);
}

// A histogram over a new domain: from the scan's counts, no pass over the voxels (voxels a
// second here say how many a pass would have had to read in the time).
void histogramFromCounts(benchmark::State& state) {
    const auto volume = loadOrSkip(state);
    if (!volume) {
        return;
    }
    const ValueDomain domain = defaultValueDomain(*volume);
    for (auto _ : state) {
        const Histogram histogram = computeHistogram(*volume, domain);
        benchmark::DoNotOptimize(histogram.counts.data());
    }
    countVoxels(state, *volume);
}

// One level of a pyramid: the mean of each 2 x 2 x 2 block, and the new level's scan.
void pyramidLevel(benchmark::State& state) {
    const auto volume = loadOrSkip(state);
    if (!volume) {
        return;
    }
    for (auto _ : state) {
        const Volume level = downsample(*volume, glm::ivec3(2));
        benchmark::DoNotOptimize(level.bytes().data());
    }
    countVoxels(state, *volume);
}

}  // namespace

BENCHMARK(memoryCopy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(scanPass)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(loadPass)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(histogramFromCounts)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(pyramidLevel)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
