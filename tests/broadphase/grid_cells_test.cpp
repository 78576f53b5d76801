// grid_cells_test.cpp — the grid layout the grid-based broad phases share (grid_cells.hpp):
// bounds that do not give a finite grid are refused with a message, and huge extents over tiny
// cells coarsen the cells instead of overflowing the cell counts.
#include "broadphase/grid_cells.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <limits>

#include "libcompute/runtime/error.hpp"

namespace viper {
namespace {

TEST(GridLayout, InfiniteBoundsAreRefusedNamingTheMethod) {
    BroadphaseSettings settings;
    settings.max_radius = 0.5f;
    settings.bounds_min = {-std::numeric_limits<float>::infinity(), 0, 0};
    settings.bounds_max = {1, 1, 1};
    EXPECT_THAT([&] { grid_layout(10, settings, "hash_grid"); },
                testing::ThrowsMessage<Error>(testing::AllOf(
                    testing::StartsWith("hash_grid: the bounds (-inf, 0.000000, 0.000000)"),
                    testing::HasSubstr("do not give a finite grid in 32-bit floats"))));
}

TEST(GridLayout, AHugeExtentOverTinyCellsCoarsensTheCells) {
    BroadphaseSettings settings;
    settings.max_radius = 1e-30f;
    settings.bounds_min = {0, 0, 0};
    settings.bounds_max = {3e38f, 1, 1};
    const vp_grid_params grid = grid_layout(10, settings, "hash_grid");
    // At most 2^24 cells (the sort's keys then take at most 24 bits).
    EXPECT_LE(cell_count(grid), std::size_t{1} << 24);
    EXPECT_GE(cell_count(grid), 1u);
    EXPECT_LE(std::bit_width(cell_count(grid) - 1), 24);
    EXPECT_GT(grid.cell_size, 3e38f / float(1 << 24) / 1.25f);
}

}  // namespace
}  // namespace viper
