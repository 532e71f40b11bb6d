#include "core/volume/volume_scan.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <span>

namespace voxscope::core {

namespace {

constexpr int kBrick = VolumeScan::kBrickSize;
constexpr int kCell = VolumeScan::kCellBlockSize;
// A brick's row is two cell-sized groups plus one voxel each side.
static_assert(kBrick == 2 * kCell);

// Merged with any range, gives that range.
constexpr ValueRange kNoRange{std::numeric_limits<std::uint16_t>::max(), 0};

ValueRange merged(ValueRange a, ValueRange b) {
    return {std::min(a.min, b.min), std::max(a.max, b.max)};
}

ValueRange merged(ValueRange a, std::uint16_t value) {
    return {std::min(a.min, value), std::max(a.max, value)};
}

int blocksOf(int voxels, int size) { return (voxels + size - 1) / size; }

// Four interleaved count arrays, so that runs of one value (air in CT) do not serialise on one
// counter.
constexpr int kCountLanes = 4;

// The per-axis reach of both block kinds over elements 0 .. n - 1 of one line (voxels of a row,
// rows of a slice, slices of the volume): brick b reads kBrick b - 1 .. kBrick b + kBrick,
// cell block c reads kCell c .. kCell c + kCell, both clamped.
bool brickReads(int b, int i) { return i >= kBrick * b - 1 && i <= kBrick * b + kBrick; }
bool cellReads(int c, int i) { return i >= kCell * c && i <= kCell * c + kCell; }

// The ranges of one slice: per row (y) for bricks and cells along x, then per block along y.
struct SliceRanges {
    glm::ivec3 bricks, cells;                     // block counts of the volume
    std::vector<ValueRange> rowBricks, rowCells;  // Y x bricks.x, Y x cells.x
    std::vector<ValueRange> bricksXY, cellsXY;    // bricks.y x bricks.x, cells.y x cells.x

    SliceRanges(glm::ivec3 dims, glm::ivec3 brickCount, glm::ivec3 cellCount)
        : bricks(brickCount),
          cells(cellCount),
          rowBricks(std::size_t(dims.y) * brickCount.x),
          rowCells(std::size_t(dims.y) * cellCount.x),
          bricksXY(std::size_t(brickCount.y) * brickCount.x),
          cellsXY(std::size_t(cellCount.y) * cellCount.x) {}
};

// Counts a row's voxels, four lanes (counts, counts + values, ...) in turn.
template <class Voxel>
void countRow(const Voxel* row, int n, std::uint64_t* counts, std::size_t values) {
    std::uint64_t* const lane0 = counts;
    std::uint64_t* const lane1 = counts + values;
    std::uint64_t* const lane2 = counts + 2 * values;
    std::uint64_t* const lane3 = counts + 3 * values;
    int x = 0;
    for (; x + 4 <= n; x += 4) {
        ++lane0[row[x]];
        ++lane1[row[x + 1]];
        ++lane2[row[x + 2]];
        ++lane3[row[x + 3]];
    }
    for (; x < n; ++x) {
        ++lane0[row[x]];
    }
}

// The range of each cell-sized group of a row's voxels (kCell g .. kCell g + 3): whole groups
// without a loop over their voxels, so that the compiler keeps this at a few instructions a
// voxel.
template <class Voxel>
void groupRanges(const Voxel* row, int n, ValueRange* groups) {
    static_assert(kCell == 4);
    const int whole = n / kCell;
    for (int g = 0; g < whole; ++g) {
        const Voxel* v = row + kCell * g;
        groups[g] = {std::uint16_t(std::min(std::min(v[0], v[1]), std::min(v[2], v[3]))),
                     std::uint16_t(std::max(std::max(v[0], v[1]), std::max(v[2], v[3])))};
    }
    if (whole * kCell < n) {
        ValueRange range = kNoRange;
        for (int x = whole * kCell; x < n; ++x) {
            range = merged(range, std::uint16_t(row[x]));
        }
        groups[whole] = range;
    }
}

// One row of n voxels: counted into `counts` when given, then each cell's and brick's range
// from its groups and the single voxels at its reach's ends.
template <class Voxel>
void scanRow(const Voxel* row, int n, std::uint64_t* counts, std::size_t values, ValueRange* groups,
             ValueRange* cells, ValueRange* bricks) {
    if (counts) {
        countRow(row, n, counts, values);
    }
    groupRanges(row, n, groups);
    const int groupCount = blocksOf(n, kCell);
    for (int c = 0; c < groupCount; ++c) {
        const int after = kCell * c + kCell;
        cells[c] = after < n ? merged(groups[c], std::uint16_t(row[after])) : groups[c];
    }
    for (int b = 0; b < blocksOf(n, kBrick); ++b) {
        ValueRange range = groups[2 * b];
        if (2 * b + 1 < groupCount) {
            range = merged(range, groups[2 * b + 1]);
        }
        if (b > 0) {
            range = merged(range, std::uint16_t(row[kBrick * b - 1]));
        }
        if (kBrick * b + kBrick < n) {
            range = merged(range, std::uint16_t(row[kBrick * b + kBrick]));
        }
        bricks[b] = range;
    }
}

// Blocks of `size` rows along y from the rows' ranges: out[by][x] over the rows that `reads`
// says block by reads (a row belongs to at most three blocks near y / size).
template <class Reads>
void mergeRows(const std::vector<ValueRange>& rows, int rowCount, int width, int size, int blocks,
               Reads reads, std::vector<ValueRange>& out) {
    std::fill(out.begin(), out.end(), kNoRange);
    for (int y = 0; y < rowCount; ++y) {
        const ValueRange* row = rows.data() + std::size_t(y) * width;
        for (int by = std::max(y / size - 1, 0); by < std::min(blocks, y / size + 2); ++by) {
            if (!reads(by, y)) {
                continue;
            }
            ValueRange* block = out.data() + std::size_t(by) * width;
            for (int x = 0; x < width; ++x) {
                block[x] = merged(block[x], row[x]);
            }
        }
    }
}

// Merges a slice's block ranges into the layer of blocks it belongs to.
void mergeIntoLayer(const std::vector<ValueRange>& slice, ValueRange* layer) {
    for (std::size_t i = 0; i < slice.size(); ++i) {
        layer[i] = merged(layer[i], slice[i]);
    }
}

template <class Voxel>
class Scanner {
public:
    Scanner(std::span<const Voxel> voxels, glm::ivec3 dims, VolumeScan& scan)
        : m_voxels(voxels), m_dims(dims), m_scan(scan) {}

    // Brick layers [b0, b1) and the cell-block layers inside them; the voxels of slices
    // kBrick b0 .. kBrick b1 - 1 counted into `counts`.
    void scanLayers(int b0, int b1, std::uint64_t* counts) const {
        const glm::ivec3 dims = m_dims;
        const std::size_t brickLayer = std::size_t(m_scan.brickCount.x) * m_scan.brickCount.y;
        const std::size_t cellLayer =
            std::size_t(m_scan.cellBlockCount.x) * m_scan.cellBlockCount.y;
        const int c0 = 2 * b0, c1 = std::min(2 * b1, m_scan.cellBlockCount.z);
        std::fill_n(m_scan.brickRanges.data() + b0 * brickLayer, (b1 - b0) * brickLayer, kNoRange);
        std::fill_n(m_scan.cellBlockRanges.data() + c0 * cellLayer, (c1 - c0) * cellLayer,
                    kNoRange);
        SliceRanges slice(dims, m_scan.brickCount, m_scan.cellBlockCount);
        std::vector<ValueRange> groups(std::size_t(blocksOf(dims.x, kCell)));
        const int zLow = std::max(kBrick * b0 - 1, 0);
        const int zHigh = std::min(kBrick * b1, dims.z - 1);
        for (int z = zLow; z <= zHigh; ++z) {
            const bool owned = z >= kBrick * b0 && z < kBrick * b1;
            scanSlice(z, owned ? counts : nullptr, groups, slice);
            for (int bz = std::max(b0, z / kBrick - 1); bz < std::min(b1, z / kBrick + 2); ++bz) {
                if (brickReads(bz, z)) {
                    mergeIntoLayer(slice.bricksXY, m_scan.brickRanges.data() + bz * brickLayer);
                }
            }
            for (int cz = std::max(c0, z / kCell - 1); cz < std::min(c1, z / kCell + 1); ++cz) {
                if (cellReads(cz, z)) {
                    mergeIntoLayer(slice.cellsXY, m_scan.cellBlockRanges.data() + cz * cellLayer);
                }
            }
        }
    }

private:
    void scanSlice(int z, std::uint64_t* counts, std::vector<ValueRange>& groups,
                   SliceRanges& slice) const {
        const glm::ivec3 dims = m_dims;
        const std::size_t values = m_scan.valueCounts.size();
        for (int y = 0; y < dims.y; ++y) {
            const std::size_t rowStart = (std::size_t(z) * dims.y + y) * dims.x;
            scanRow(m_voxels.data() + rowStart, dims.x, counts, values, groups.data(),
                    slice.rowCells.data() + std::size_t(y) * slice.cells.x,
                    slice.rowBricks.data() + std::size_t(y) * slice.bricks.x);
        }
        mergeRows(slice.rowBricks, dims.y, slice.bricks.x, kBrick, slice.bricks.y, brickReads,
                  slice.bricksXY);
        mergeRows(slice.rowCells, dims.y, slice.cells.x, kCell, slice.cells.y, cellReads,
                  slice.cellsXY);
    }

    std::span<const Voxel> m_voxels;
    glm::ivec3 m_dims;
    VolumeScan& m_scan;
};

// Brick layers a task takes at least: its slab's two border slices are read twice, so a slab of
// 4 layers (32 slices) reads 1/16 more than the voxels.
constexpr int kLayersPerTask = 4;

template <class Voxel>
void countAndRange(std::span<const Voxel> voxels, glm::ivec3 dims, VolumeScan& scan) {
    const std::size_t values = std::size_t{1} << (8 * sizeof(Voxel));
    scan.valueCounts.assign(values, 0);
    tbb::enumerable_thread_specific<std::vector<std::uint64_t>> laneCounts(
        [&] { return std::vector<std::uint64_t>(kCountLanes * values, 0); });
    const Scanner<Voxel> scanner(voxels, dims, scan);
    tbb::parallel_for(tbb::blocked_range<int>(0, scan.brickCount.z, kLayersPerTask),
                      [&](const tbb::blocked_range<int>& layers) {
                          scanner.scanLayers(layers.begin(), layers.end(),
                                             laneCounts.local().data());
                      });
    for (const std::vector<std::uint64_t>& lanes : laneCounts) {
        for (std::size_t lane = 0; lane < kCountLanes; ++lane) {
            for (std::size_t value = 0; value < values; ++value) {
                scan.valueCounts[value] += lanes[lane * values + value];
            }
        }
    }
}

template <class Voxel>
VolumeScan scanAll(std::span<const Voxel> voxels, glm::ivec3 dims) {
    VolumeScan scan;
    scan.brickCount = {blocksOf(dims.x, kBrick), blocksOf(dims.y, kBrick),
                       blocksOf(dims.z, kBrick)};
    scan.cellBlockCount = {blocksOf(dims.x, kCell), blocksOf(dims.y, kCell),
                           blocksOf(dims.z, kCell)};
    scan.brickRanges.resize(std::size_t(scan.brickCount.x) * scan.brickCount.y * scan.brickCount.z);
    scan.cellBlockRanges.resize(std::size_t(scan.cellBlockCount.x) * scan.cellBlockCount.y *
                                scan.cellBlockCount.z);
    countAndRange(voxels, dims, scan);
    scan.held = VoxelBytes(scan.byteCount());
    return scan;
}

}  // namespace

ValueRange VolumeScan::valueRange(std::optional<std::uint16_t> leftOut) const {
    const auto holdsValue = [&](std::size_t value) {
        return valueCounts[value] > 0 && !(leftOut && value == *leftOut);
    };
    std::size_t low = 0;
    while (low < valueCounts.size() && !holdsValue(low)) {
        ++low;
    }
    if (low == valueCounts.size()) {
        return {};
    }
    std::size_t high = valueCounts.size() - 1;
    while (!holdsValue(high)) {
        --high;
    }
    return {std::uint16_t(low), std::uint16_t(high)};
}

std::uint64_t VolumeScan::byteCount() const {
    return valueCounts.size() * sizeof(std::uint64_t) +
           (brickRanges.size() + cellBlockRanges.size()) * sizeof(ValueRange);
}

VolumeScan scanVoxels(std::span<const std::uint8_t> voxels, glm::ivec3 dims) {
    return scanAll(voxels, dims);
}

VolumeScan scanVoxels(std::span<const std::uint16_t> voxels, glm::ivec3 dims) {
    return scanAll(voxels, dims);
}

}  // namespace voxscope::core
