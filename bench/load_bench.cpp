// Loading, histogram, brick occupancy and gradient throughput on the real volumes of ../shared/data
// (skipped when absent). Bytes per second are file bytes. Two ceilings to compare a load with:
// readFile reads the file from the page cache into a buffer it reuses (no page faults),
// readFileFresh into a new buffer from operator new each time (what a naive loader pays).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "core/cpu/fast/fast_skip_tables.h"
#include "core/cpu/fast/fast_tables.h"
#include "core/cpu/slice_image.h"
#include "core/io/raw_loader.h"
#include "core/transfer/brick_occupancy.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/histogram.h"
#include "core/volume/volume_slice.h"

namespace {

using namespace voxscope::core;

std::filesystem::path dataFile(const char* name) {
    return std::filesystem::path(VOXSCOPE_DATA_DIR) / name;
}

bool skipWithoutData(benchmark::State& state, const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) {
        state.SkipWithError(("real data not found: " + path.string()).c_str());
        return true;
    }
    return false;
}

void readFile(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const auto size = std::filesystem::file_size(path);
    std::vector<char> buffer(size);
    for (auto _ : state) {
        std::ifstream in(path, std::ios::binary);
        in.read(buffer.data(), std::streamsize(size));
        benchmark::DoNotOptimize(buffer.data());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations() * size));
}

void readFileFresh(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const auto size = std::filesystem::file_size(path);
    for (auto _ : state) {
        const auto buffer = std::make_unique_for_overwrite<char[]>(size);
        std::ifstream in(path, std::ios::binary);
        in.read(buffer.get(), std::streamsize(size));
        benchmark::DoNotOptimize(buffer.get());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations() * size));
}

void loadRawFile(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    for (auto _ : state) {
        const Volume volume = loadRaw(path);
        benchmark::DoNotOptimize(volume.valueRange());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations() * std::filesystem::file_size(path)));
}

void loadAndHistogram(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    for (auto _ : state) {
        const Volume volume = loadRaw(path);
        const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
        benchmark::DoNotOptimize(histogram.counts.data());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations() * std::filesystem::file_size(path)));
}

void histogramOnly(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const Volume volume = loadRaw(path);
    for (auto _ : state) {
        const Histogram histogram = computeHistogram(volume, defaultValueDomain(volume));
        benchmark::DoNotOptimize(histogram.counts.data());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations() * volume.byteCount()));
}

// The precomputed gradients a shaded volume's upload builds (core::GradientVolume).
void gradientVolume(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const Volume volume = loadRaw(path);
    for (auto _ : state) {
        const GradientVolume gradients(volume);
        benchmark::DoNotOptimize(gradients.texels().data());
    }
    state.SetItemsProcessed(std::int64_t(state.iterations() * volume.voxelCount()));
}

// What a transfer-function edit costs the empty-space skipping: the bricks' occupancy under the
// new function (an alpha prefix sum, then O(1) a brick).
void brickOccupancy(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const Volume volume = loadRaw(path);
    const BrickGrid bricks(volume);
    const TransferFunction ramp;
    for (auto _ : state) {
        const std::vector<std::uint8_t> occupied =
            brickOccupancy(bricks, ramp, defaultValueDomain(volume));
        benchmark::DoNotOptimize(occupied.data());
    }
    state.SetItemsProcessed(std::int64_t(state.iterations() * bricks.ranges().size()));
}

// What a transfer-function edit costs the fast CPU caster before its first frame: occupancy,
// the nine distance maps and the cell blocks' flags (a new function each time: no cache hit).
void fastSkipTables(benchmark::State& state, const char* name) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const Volume volume = loadRaw(path);
    const BrickGrid bricks(volume);
    const ValueDomain domain = defaultValueDomain(volume);
    TransferFunction ramp;
    int edit = 0;
    for (auto _ : state) {
        ramp.setEntry(0, {0.0f, 0.0f, 0.0f, 1e-6f * float(++edit % 1000)});
        const StepTransferTable table(ramp, domain, 0.5f);
        benchmark::DoNotOptimize(skipTablesFor(bricks, ramp, domain, 0.5f, table.lanes()).get());
    }
}

// One step of a slice view (issue 17): the plane, its trilinear samples at the natural size and
// the grey through the default window. Items are pixels.
void sliceStep(benchmark::State& state, const char* name, SliceAxis axis) {
    const auto path = dataFile(name);
    if (skipWithoutData(state, path)) {
        return;
    }
    const Volume volume = loadRaw(path);
    const WindowLevel window = defaultWindowLevel(volume);
    int index = 0;
    std::int64_t pixels = 0;
    for (auto _ : state) {
        SlicePlane plane = slicePlane(volume, axis);
        plane = slicePlane(volume, axis, {index++ % plane.count, {}, {}});
        const std::vector<float> stored = sampleSlice(volume, plane);
        const Image image = sliceImage(volume, plane, stored, window);
        benchmark::DoNotOptimize(image.pixels.data());
        pixels += std::int64_t(image.pixels.size());
    }
    state.SetItemsProcessed(pixels);
}

}  // namespace

BENCHMARK_CAPTURE(fastSkipTables, cthead16, "cthead16.raw")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(fastSkipTables, pancreas16, "pancreas16.raw")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(brickOccupancy, foot, "foot.raw")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(brickOccupancy, pancreas16, "pancreas16.raw")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(gradientVolume, foot, "foot.raw")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(gradientVolume, pancreas16, "pancreas16.raw")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(readFile, pancreas16, "pancreas16.raw")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readFileFresh, pancreas16, "pancreas16.raw")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadRawFile, pancreas16, "pancreas16.raw")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(histogramOnly, pancreas16, "pancreas16.raw")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadAndHistogram, pancreas16, "pancreas16.raw")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadAndHistogram, foot, "foot.raw")->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(sliceStep, pancreas16Axial, "pancreas16.raw", SliceAxis::Axial)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sliceStep, pancreas16Coronal, "pancreas16.raw", SliceAxis::Coronal)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sliceStep, pancreas16Sagittal, "pancreas16.raw", SliceAxis::Sagittal)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
