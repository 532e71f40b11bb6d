#include "core/cpu/fast/fast_skip_tables.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <deque>
#include <glm/common.hpp>
#include <mutex>

#include "core/transfer/brick_occupancy.h"
#include "core/volume/brick_grid.h"

namespace voxscope::core {

namespace {

// Per cell block of the grid, 1 where one of its samples may classify to an opacity above 0
// through the lanes' table, with 3 bytes of padding for the lanes' 32-bit gathers. A sample
// reads nodes floor(p) and floor(p) + 1 for its position p in nodes; the values of a block's
// samples lie within its range (trilinear weights in [0, 1]) and p grows with the value, so
// nodes floor(p(min)) .. floor(p(max)) + 1 are all it can read; one more on each side covers
// any rounding in this scalar p against the lanes'.
std::vector<std::uint8_t> visibleCellBlocks(const BrickGrid& grid, const simd::Table& table) {
    const int nodeCount = int(table.lastNode) + 2;  // with the padding node
    std::vector<int> visibleBefore(std::size_t(nodeCount) + 1, 0);
    for (int node = 0; node < nodeCount; ++node) {
        visibleBefore[std::size_t(node) + 1] =
            visibleBefore[std::size_t(node)] + (table.alpha[node] > 0.0f ? 1 : 0);
    }
    const auto nodeOf = [&](float value) {
        return int(std::clamp((value - table.low) * table.nodesPerValue, 0.0f, table.lastNode));
    };
    const std::vector<ValueRange>& ranges = grid.cellBlockRanges();
    std::vector<std::uint8_t> visible(ranges.size() + 3, 0);
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        const int first = std::max(nodeOf(float(ranges[i].min)) - 1, 0);
        const int last = std::min(nodeOf(float(ranges[i].max)) + 2, nodeCount - 1);
        visible[i] = visibleBefore[std::size_t(last) + 1] > visibleBefore[std::size_t(first)];
    }
    return visible;
}

std::shared_ptr<const SkipTables> buildSkipTables(const BrickGrid& grid,
                                                  const TransferFunction& function,
                                                  ValueDomain domain, const simd::Table& lanes) {
    auto tables = std::make_shared<SkipTables>();
    const std::vector<std::uint8_t> occupied = brickOccupancy(grid, function, domain);
    const glm::ivec3 n = grid.brickCount();
    tables->occupiedLow = n;
    for (int z = 0; z < n.z; ++z) {
        for (int y = 0; y < n.y; ++y) {
            for (int x = 0; x < n.x; ++x) {
                if (occupied[grid.index({x, y, z})]) {
                    tables->occupiedLow = glm::min(tables->occupiedLow, glm::ivec3(x, y, z));
                    tables->occupiedHigh = glm::max(tables->occupiedHigh, glm::ivec3(x, y, z));
                }
            }
        }
    }
    // Ten independent tables: a few milliseconds on a 512 x 512 x 134 volume, once per function.
    tbb::parallel_for(0, 10, [&](int job) {
        if (job < 8) {
            tables->forwardEmptyDistance[std::size_t(job)] =
                grid.forwardEmptyDistance(occupied, job);
        } else if (job == 8) {
            tables->emptyDistance = grid.emptyDistance(occupied);
        } else {
            tables->visibleCellBlocks = visibleCellBlocks(grid, lanes);
        }
    });
    return tables;
}

// Everything the tables depend on.
struct SkipKey {
    std::uint64_t grid;
    std::array<float, kTransferEntryCount> opacities;
    ValueDomain domain;
    float stepVoxels;
    bool operator==(const SkipKey&) const = default;
};

SkipKey keyOf(const BrickGrid& grid, const TransferFunction& function, ValueDomain domain,
              float stepVoxels) {
    SkipKey key{grid.serial(), {}, domain, stepVoxels};
    for (int i = 0; i < kTransferEntryCount; ++i) {
        key.opacities[std::size_t(i)] = function.entry(i).a;
    }
    return key;
}

}  // namespace

std::shared_ptr<const SkipTables> skipTablesFor(const BrickGrid& grid,
                                                const TransferFunction& function,
                                                ValueDomain domain, float stepVoxels,
                                                const simd::Table& lanes) {
    // A few: the application's views and the preset gallery's thumbnails render one volume
    // under several functions in turn.
    constexpr std::size_t kKept = 4;
    struct Entry {
        SkipKey key;
        std::shared_ptr<const SkipTables> tables;
    };
    static std::mutex mutex;
    static std::deque<Entry> cache;  // the most recently used first
    const SkipKey key = keyOf(grid, function, domain, stepVoxels);
    {
        const std::lock_guard lock(mutex);
        const auto found =
            std::find_if(cache.begin(), cache.end(), [&](const Entry& e) { return e.key == key; });
        if (found != cache.end()) {
            Entry entry = *found;
            cache.erase(found);
            cache.push_front(entry);
            return entry.tables;
        }
    }
    // Built outside the lock: two threads missing at once both build, and both results are
    // the same.
    std::shared_ptr<const SkipTables> tables = buildSkipTables(grid, function, domain, lanes);
    const std::lock_guard lock(mutex);
    cache.push_front({key, tables});
    if (cache.size() > kKept) {
        cache.pop_back();
    }
    return tables;
}

}  // namespace voxscope::core
