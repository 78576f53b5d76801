// Specification: the sorted hash grid's sort is a true reordering — the ids form a permutation,
// cells ascend, ids ascend within a cell, cell c is exactly [cell_start[c], cell_start[c + 1]),
// and the centres are gathered bit for bit into that order; every cell start before or after a
// single occupied cell is still written; a NaN centre is nobody's neighbour; on a lattice with
// every face pair at the cutoff (to within float rounding) its lists equal the uniform grid's
// entry for entry; one object rebuilds through an empty cloud and reports its builds and memory.
// The properties every method shares (exact lists on random, lattice, clustered, polydisperse,
// out-of-bounds and far-off clouds up to 100k particles, lists equal to binning's, rebuilds with
// changed counts) are in broadphase_methods_test.cpp.
#include "broadphase/hash_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>

#include "broadphase/uniform_grid.hpp"
#include "broadphase_fixtures.hpp"

namespace viper {
namespace {

using namespace viper::testing;

using Lists = std::vector<std::vector<std::uint32_t>>;

// Uploads the cloud, builds the method's lists over [min, max] and downloads them.
Lists build(Broadphase& method, const Cloud& cloud, float skin, Float3 min, Float3 max) {
    const DeviceCloud device(cloud);
    method.build(device.particles(), settings_for(cloud, skin, min, max));
    return read_lists(method, cloud.size());
}

TEST(HashGrid, SortedIdsArePermutationAndCellStartsBoundEachCell) {
    // Centres fill [-1, 11]^3 over a grid on [0, 10]^3, so the border cells also take the
    // clamped outsiders.
    HashGrid grid(test_context());
    const auto cloud = random_cloud(5000, 12.0, 0.2, 0.5, 43, -1.0);
    const DeviceCloud device(cloud);
    grid.build_cells(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {10, 10, 10}));
    auto& buffers = test_context().buffers();
    const auto n = cloud.size();
    const auto& g = grid.grid();
    const std::size_t cells = std::size_t{g.cells_x} * g.cells_y * g.cells_z;
    const auto hi = buffers.read_all<cl_float4>(device.particles().position);
    auto ids = buffers.read_all<std::uint32_t>(grid.sorted_ids());
    auto keys = buffers.read_all<std::uint32_t>(grid.sorted_cells());
    auto start = buffers.read_all<std::uint32_t>(grid.cell_start());
    const auto sorted_hi = buffers.read_all<cl_float4>(grid.sorted_particles().position);
    ids.resize(n);
    keys.resize(n);
    start.resize(cells + 1);

    std::vector<std::uint32_t> seen(ids);
    std::sort(seen.begin(), seen.end());
    std::vector<std::uint32_t> identity(n);
    std::iota(identity.begin(), identity.end(), 0u);
    EXPECT_EQ(seen, identity) << "sorted ids are not a permutation";

    EXPECT_EQ(start.front(), 0u);
    EXPECT_EQ(start.back(), n);
    EXPECT_TRUE(std::is_sorted(start.begin(), start.end()));
    for (std::size_t p = 0; p < n; ++p) {
        // The device's cell, recomputed on the host with the same float operations (IEEE, no
        // contraction possible in (x - o) * s): exact.
        std::uint32_t cell[3];
        const std::uint32_t dims[3] = {g.cells_x, g.cells_y, g.cells_z};
        for (int c = 0; c < 3; ++c) {
            const float scaled = (hi[ids[p]].s[c] - g.origin.s[c]) * g.inverse_cell_size;
            cell[c] = static_cast<std::uint32_t>(
                std::clamp(std::floor(scaled), 0.f, static_cast<float>(dims[c] - 1)));
        }
        ASSERT_EQ(keys[p], (cell[2] * g.cells_y + cell[1]) * g.cells_x + cell[0]) << p;
        ASSERT_LE(start[keys[p]], p);
        ASSERT_LT(p, start[keys[p] + 1]);
        if (p > 0 && keys[p] == keys[p - 1]) {
            ASSERT_LT(ids[p - 1], ids[p]) << "ids within a cell keep ascending (stable sort)";
        }
        ASSERT_EQ(std::memcmp(&sorted_hi[p], &hi[ids[p]], sizeof(cl_float4)), 0)
            << "centre of sorted position " << p << " was not gathered";
    }
}

TEST(HashGrid, ParticlesInTheFirstOrLastCellOnly) {
    // Every cell start before or after the occupied one must still be written.
    for (const double offset : {0.0, 9.0}) {
        HashGrid grid(test_context());
        const auto cloud = random_cloud(300, 0.9, 0.1, 0.5, 23, offset);
        const auto lists = build(grid, cloud, 0.f, {0, 0, 0}, {10, 10, 10});
        EXPECT_GT(expect_same_lists(cloud, 0.0, lists, "offset " + std::to_string(offset)), 0u);
    }
}

TEST(HashGrid, ANanCentreIsNobodysNeighbour) {
    HashGrid grid(test_context());
    auto cloud = random_cloud(500, 5.0, 0.5, 0.5, 29);
    cloud.centres[17][1] = std::numeric_limits<double>::quiet_NaN();
    const auto lists = build(grid, cloud, 0.f, {0, 0, 0}, {5, 5, 5});
    EXPECT_TRUE(lists[17].empty());
    for (const auto& list : lists)
        EXPECT_EQ(std::count(list.begin(), list.end(), 17u), 0);
    EXPECT_GT(expect_same_lists(cloud, 0.0, lists), 0u);
}

TEST(HashGrid, OnALatticeWithEveryFacePairAtTheCutoffListsEqualTheUniformGrid) {
    // Touching spheres (spacing 1.1 = 2R, no skin): every face pair sits on the cutoff to within
    // float rounding, where the reference comparison tolerates either answer. 1.1 is not a float,
    // so the rounding of each pair's compensated difference decides, and some pairs fall inside
    // and some outside. Both grids decide with the same float rule (grid_cells.h), so here not
    // even those pairs may differ: the comparison is exact, counts and entries.
    auto cloud = lattice_cloud(1000, 5);
    for (auto& centre : cloud.centres)
        for (auto& x : centre)
            x *= 1.1;
    cloud.radii.assign(cloud.size(), 0.55);
    HashGrid hash(test_context());
    UniformGrid uniform(test_context());
    const auto expected = build(uniform, cloud, 0.f, {0, 0, 0}, {11, 11, 11});
    const auto lists = build(hash, cloud, 0.f, {0, 0, 0}, {11, 11, 11});
    EXPECT_EQ(lists, expected);
    // Not a void comparison: some face pairs (6 * 1000 - 6 * 100 in all) are in, some out.
    std::size_t pairs = 0;
    for (const auto& list : lists)
        pairs += list.size();
    EXPECT_GT(pairs, 0u);
    EXPECT_LT(pairs, 6u * 1000 - 6u * 100);
    expect_same_lists(cloud, 0.0, lists, "lattice at the cutoff");
}

TEST(HashGrid, RebuildsThroughAnEmptyCloudAndReportsItsMemory) {
    // One object and one set of particle buffers over 1000, 0 and 4000 particles: the empty
    // build must neither fail nor leave stale cells for the next one.
    HashGrid grid(test_context());
    DeviceCloud device(random_cloud(1000, 10.0, 0.3, 0.5, 47));
    for (const std::size_t n : {1000, 0, 4000}) {
        const auto cloud = random_cloud(n, 10.0, 0.3, 0.5, 47 + n);
        grid.build(device.upload(cloud), settings_for(cloud, 0.05f, {0, 0, 0}, {10, 10, 10}));
        EXPECT_EQ(expect_same_lists(cloud, 0.05, read_lists(grid, n)) > 0, n > 0) << n;
    }
    const auto stats = grid.stats();
    EXPECT_EQ(stats.builds, 3u);
    // At least the lists, ids, cells and sorted centres of 4000 particles.
    EXPECT_GE(stats.device_bytes, 4000u * (grid.lists().capacity * 4 + 4 + 4 + 4 + 2 * 16));
    EXPECT_EQ(grid.name(), "hash_grid");
}

}  // namespace
}  // namespace viper
