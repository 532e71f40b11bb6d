#include "core/volume/brick_grid.h"

#include <gtest/gtest.h>

#include "core/cpu/cpu_ray_marcher.h"
#include "core/io/raw_loader.h"
#include "core/io/transfer_function_io.h"
#include "core/transfer/brick_occupancy.h"
#include "test_files.h"
#include "test_volumes.h"

namespace voxscope::core {
namespace {

using voxscope::test::constantFunction;
using voxscope::test::constantVolume;

TEST(BrickGrid, RangesReachOneVoxelIntoTheNeighbours) {
    // 24 x 8 x 8: three bricks along x. A bright voxel at x = 8 is the first of brick 1, and
    // also within reach of brick 0 (which reads up to x = 8) but not of brick 2 (from x = 15).
    Volume volume = constantVolume({24, 8, 8}, 10);
    volume.voxels8()[volume.index(8, 3, 3)] = 200;
    volume.updateValueRange();
    const BrickGrid grid(volume);
    EXPECT_EQ(grid.brickCount(), glm::ivec3(3, 1, 1));
    EXPECT_EQ(grid.range({0, 0, 0}).max, 200);
    EXPECT_EQ(grid.range({1, 0, 0}).max, 200);
    EXPECT_EQ(grid.range({2, 0, 0}).max, 10);
    EXPECT_EQ(grid.range({2, 0, 0}).min, 10);
}

TEST(BrickGrid, CellBlocksHoldTheVoxelsTheirCellsRead) {
    // 10 x 9 x 8: blocks of cells 4^3 by their lower corner, 3 x 3 x 2 of them. A bright voxel
    // at (4, 8, 5) is read by cells with corners x 3..4, y 7..8, z 4..5: blocks x 0 and 1, y 1
    // and 2, z 1 (corner z 3 lies in block 0 but its cell reads z 3..4, not 5).
    Volume volume = constantVolume({10, 9, 8}, 10);
    volume.voxels8()[volume.index(4, 8, 5)] = 200;
    volume.updateValueRange();
    const BrickGrid grid(volume);
    ASSERT_EQ(grid.cellBlockCount(), glm::ivec3(3, 3, 2));
    const std::vector<ValueRange>& ranges = grid.cellBlockRanges();
    ASSERT_EQ(ranges.size(), 18u);
    for (int z = 0; z < 2; ++z) {
        for (int y = 0; y < 3; ++y) {
            for (int x = 0; x < 3; ++x) {
                const bool reads = x <= 1 && y >= 1 && z == 1;
                const ValueRange range = ranges[std::size_t((z * 3 + y) * 3 + x)];
                EXPECT_EQ(range.max, reads ? 200 : 10) << x << " " << y << " " << z;
                EXPECT_EQ(range.min, 10);
            }
        }
    }
}

TEST(BrickGrid, ForwardEmptyDistanceIsTheCubeAheadThatAvoidsAnOccupiedBrick) {
    const BrickGrid grid(constantVolume({40, 32, 24}, 0));  // 5 x 4 x 3 bricks
    std::vector<std::uint8_t> occupied(60, 0);
    occupied[grid.index({3, 1, 1})] = 1;
    const std::vector<std::uint8_t> ahead = grid.forwardEmptyDistance(occupied, 0);  // + + +
    EXPECT_EQ(ahead[grid.index({0, 0, 0})], 3);  // the cube of side 4 reaches (3, 1, 1)
    EXPECT_EQ(ahead[grid.index({2, 0, 0})], 1);
    EXPECT_EQ(ahead[grid.index({3, 1, 1})], 0);
    EXPECT_EQ(ahead[grid.index({4, 1, 1})], BrickGrid::kMaxEmptyDistance);          // past it
    const std::vector<std::uint8_t> back = grid.forwardEmptyDistance(occupied, 1);  // - + +
    EXPECT_EQ(back[grid.index({4, 1, 1})], 1);
    EXPECT_EQ(back[grid.index({0, 0, 0})], BrickGrid::kMaxEmptyDistance);
    const std::vector<std::uint8_t> backDown = grid.forwardEmptyDistance(occupied, 3);  // - - +
    EXPECT_EQ(backDown[grid.index({4, 3, 0})], 2);  // side 3 reaches y = 1
}

// Against the definition, by brute force: the largest side s (at most the cap) such that
// every brick of the cube of side s at the brick, reaching the octant's way, is empty (beyond
// the grid counts as empty), for every octant of a grid of scattered occupied bricks.
TEST(BrickGrid, ForwardEmptyDistanceIsTheLargestEmptyCubeInEveryOctant) {
    const BrickGrid grid(constantVolume({56, 48, 40}, 0));  // 7 x 6 x 5 bricks
    const glm::ivec3 n = grid.brickCount();
    std::vector<std::uint8_t> occupied(std::size_t(n.x * n.y * n.z), 0);
    for (std::size_t i = 0; i < occupied.size(); ++i) {
        occupied[i] = (i * 7919) % 23 == 0 ? 1 : 0;
    }
    const auto emptyCube = [&](glm::ivec3 corner, glm::ivec3 sign, int side) {
        for (int z = 0; z < side; ++z) {
            for (int y = 0; y < side; ++y) {
                for (int x = 0; x < side; ++x) {
                    const glm::ivec3 b = corner + glm::ivec3(x, y, z) * sign;
                    if (glm::all(glm::greaterThanEqual(b, glm::ivec3(0))) &&
                        glm::all(glm::lessThan(b, n)) && occupied[grid.index(b)]) {
                        return false;
                    }
                }
            }
        }
        return true;
    };
    for (int octant = 0; octant < 8; ++octant) {
        const glm::ivec3 sign((octant & 1) ? -1 : 1, (octant & 2) ? -1 : 1, (octant & 4) ? -1 : 1);
        const std::vector<std::uint8_t> sizes = grid.forwardEmptyDistance(occupied, octant);
        for (int z = 0; z < n.z; ++z) {
            for (int y = 0; y < n.y; ++y) {
                for (int x = 0; x < n.x; ++x) {
                    const glm::ivec3 b(x, y, z);
                    int side = 0;
                    // Past 8 bricks every cube leaves the grid's occupied ones behind.
                    while (side < 9 && emptyCube(b, sign, side + 1)) {
                        ++side;
                    }
                    const int expected = side == 9 ? BrickGrid::kMaxEmptyDistance : side;
                    ASSERT_EQ(sizes[grid.index(b)], expected)
                        << "octant " << octant << ", brick " << x << " " << y << " " << z;
                }
            }
        }
    }
}

// Both kinds of range against their definition, voxel by voxel, on noise of sizes that are
// no multiple of a brick: bricks read [8b - 1, 8b + 8], cell blocks [4c, 4c + 4], clamped.
TEST(BrickGrid, RangesAreTheSmallestAndLargestVoxelEachBlockReads) {
    Volume volume({21, 19, 13}, glm::vec3(1.0f), VoxelType::UInt16);
    std::uint32_t state = 12345;
    for (std::uint16_t& voxel : volume.voxels16()) {
        state = state * 1664525u + 1013904223u;
        voxel = std::uint16_t(state >> 16);
    }
    volume.updateValueRange();
    const BrickGrid grid(volume);
    const auto expected = [&](glm::ivec3 block, int size, int lowReach, int highReach) {
        const glm::ivec3 low = glm::max(block * size + lowReach, glm::ivec3(0));
        const glm::ivec3 high = glm::min(block * size + size - 1 + highReach, volume.dims() - 1);
        ValueRange range{65535, 0};
        for (int z = low.z; z <= high.z; ++z) {
            for (int y = low.y; y <= high.y; ++y) {
                for (int x = low.x; x <= high.x; ++x) {
                    const std::uint16_t v = volume.at(x, y, z);
                    range = {std::min(range.min, v), std::max(range.max, v)};
                }
            }
        }
        return range;
    };
    const auto expectAll = [&](glm::ivec3 count, const std::vector<ValueRange>& ranges, int size,
                               int lowReach, int highReach) {
        ASSERT_EQ(ranges.size(), std::size_t(count.x * count.y * count.z));
        std::size_t i = 0;
        for (int z = 0; z < count.z; ++z) {
            for (int y = 0; y < count.y; ++y) {
                for (int x = 0; x < count.x; ++x, ++i) {
                    const ValueRange want = expected({x, y, z}, size, lowReach, highReach);
                    ASSERT_EQ(ranges[i].min, want.min) << size << ": " << x << " " << y << " " << z;
                    ASSERT_EQ(ranges[i].max, want.max) << size << ": " << x << " " << y << " " << z;
                }
            }
        }
    };
    expectAll(grid.brickCount(), grid.ranges(), BrickGrid::kBrickSize, -1, 1);
    expectAll(grid.cellBlockCount(), grid.cellBlockRanges(), BrickGrid::kCellBlockSize, 0, 1);
}

TEST(BrickGrid, OccupancyFollowsTheEntriesALinearLookupCanRead) {
    // Opacity only at entries 100 to 110.
    TransferFunction function = constantFunction(glm::vec4(1.0f, 1.0f, 1.0f, 0.0f));
    for (int i = 100; i <= 110; ++i) {
        function.setEntry(i, glm::vec4(1.0f));
    }
    const auto occupiedWith = [&](std::uint8_t low, std::uint8_t high) {
        Volume volume = constantVolume({8, 8, 8}, low);
        volume.voxels8()[0] = high;
        volume.updateValueRange();
        return brickOccupancy(BrickGrid(volume), function, defaultValueDomain(volume))[0];
    };
    EXPECT_EQ(occupiedWith(0, 98), 0);     // reads entries 0..99 at most
    EXPECT_EQ(occupiedWith(0, 99), 1);     // values just above 99 blend in entry 100
    EXPECT_EQ(occupiedWith(111, 255), 0);  // from 111 up: entry 111 and beyond
    EXPECT_EQ(occupiedWith(110, 255), 1);
    EXPECT_EQ(occupiedWith(0, 255), 1);  // a range that spans the opaque entries
}

// Images with skipping must equal those without, to the bit.
void expectSameWithAndWithoutSkipping(const Volume& volume, const TransferFunction& function,
                                      OrbitCamera camera, RenderSettings settings) {
    const BrickGrid grid(volume);
    VolumeScene plain{volume, function, defaultValueDomain(volume)};
    VolumeScene skipping = plain;
    skipping.bricks = &grid;
    const Image a = renderCpu(plain, camera, settings, 64, 64);
    const Image b = renderCpu(skipping, camera, settings, 64, 64);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
    }
}

std::vector<RenderSettings> allModes() {
    RenderSettings frontToBack, backToFront, mip, jittered;
    backToFront.compositing = Compositing::BackToFront;
    mip.mode = RenderMode::MaximumIntensityProjection;
    jittered.jitter = true;
    return {frontToBack, backToFront, mip, jittered};
}

// The Chebyshev distance from each brick to the nearest occupied one, by brute force.
std::vector<std::uint8_t> bruteForceDistance(const BrickGrid& grid,
                                             const std::vector<std::uint8_t>& occupied) {
    const glm::ivec3 n = grid.brickCount();
    std::vector<std::uint8_t> distance(occupied.size());
    for (int z = 0; z < n.z; ++z) {
        for (int y = 0; y < n.y; ++y) {
            for (int x = 0; x < n.x; ++x) {
                int nearest = BrickGrid::kMaxEmptyDistance;
                for (int oz = 0; oz < n.z; ++oz) {
                    for (int oy = 0; oy < n.y; ++oy) {
                        for (int ox = 0; ox < n.x; ++ox) {
                            if (occupied[grid.index({ox, oy, oz})]) {
                                const glm::ivec3 d = glm::abs(glm::ivec3(ox - x, oy - y, oz - z));
                                nearest = std::min(nearest, std::max({d.x, d.y, d.z}));
                            }
                        }
                    }
                }
                distance[grid.index({x, y, z})] = std::uint8_t(nearest);
            }
        }
    }
    return distance;
}

TEST(BrickGrid, EmptyDistanceIsTheChebyshevDistanceToTheNearestOccupiedBrick) {
    const BrickGrid grid(constantVolume({7 * 8, 5 * 8, 6 * 8}, 0));  // 7 x 5 x 6 bricks
    // One occupied brick: distances grow by one per ring of bricks around it.
    std::vector<std::uint8_t> occupied(grid.ranges().size(), 0);
    occupied[grid.index({2, 1, 3})] = 1;
    const std::vector<std::uint8_t> distance = grid.emptyDistance(occupied);
    EXPECT_EQ(distance[grid.index({2, 1, 3})], 0);
    EXPECT_EQ(distance[grid.index({3, 2, 4})], 1);  // a corner neighbour
    EXPECT_EQ(distance[grid.index({6, 1, 3})], 4);
    EXPECT_EQ(distance[grid.index({6, 4, 0})], 4);  // max(4, 3, 3)
    EXPECT_EQ(distance, bruteForceDistance(grid, occupied));

    // A scattered pattern, against brute force.
    for (std::size_t i = 0; i < occupied.size(); ++i) {
        occupied[i] = (i * 2654435761u) % 23 == 0 ? 1 : 0;
    }
    EXPECT_EQ(grid.emptyDistance(occupied), bruteForceDistance(grid, occupied));

    // Nothing occupied: every brick may leap as far as the cap allows.
    std::fill(occupied.begin(), occupied.end(), 0);
    for (const std::uint8_t d : grid.emptyDistance(occupied)) {
        EXPECT_EQ(d, BrickGrid::kMaxEmptyDistance);
    }
}

TEST(EmptySpaceSkipping, ThinStructuresAtBrickBordersStayExactlyTheSame) {
    // The planes at brick borders, plus a thin rod along y at a brick corner.
    Volume volume = voxscope::test::thinPlanesVolume({40, 40, 40});
    for (int y = 0; y < 40; ++y) {
        volume.voxels8()[volume.index(31, y, 32)] = 255;
    }
    volume.updateValueRange();
    const TransferFunction function = voxscope::test::thinPlanesFunction();
    for (const RenderSettings& settings : allModes()) {
        for (const float azimuth : {0.0f, 37.0f, 90.0f}) {
            OrbitCamera camera;
            camera.azimuthDeg = azimuth;
            expectSameWithAndWithoutSkipping(volume, function, camera, settings);
        }
    }
}

TEST(EmptySpaceSkipping, LobsterWithItsDesignedTransferFunctionIsExactlyTheSame) {
    const auto path = voxscope::test::realDataFile("lobster.raw");
    VOXSCOPE_REQUIRE_DATA(path);
    const Volume volume = loadRaw(path);
    const TransferFunction function =
        readTransferFunction(std::filesystem::path(VOXSCOPE_SOURCE_DIR) / "results/lobster.json")
            .function;
    for (const RenderSettings& settings : allModes()) {
        expectSameWithAndWithoutSkipping(volume, function, OrbitCamera(), settings);
    }
}

}  // namespace
}  // namespace voxscope::core
