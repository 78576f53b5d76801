// Specification: the projected-grid broad phase (thesis §3.2) keeps, per plane cell, a bit field
// of the particles whose projected cell is within one cell of it, and per 128-particle group a
// counter of those bits; its lists are exact at particle counts around the word (32) and group
// (128) boundaries, with centres at +-1e30 or NaN, and on a lattice whose edge neighbours lie in
// diagonal plane cells; its incremental update leaves the bit fields and counters word for word
// as a rebuild from scratch would; a new count or region rebuilds; it reports its memory and
// refuses, naming the sizes, a structure that would not fit the device. The properties every
// method shares (exact lists on random, clustered, polydisperse and far-off clouds, lists equal
// to binning's, growing lists) are in broadphase_methods_test.cpp.
#include "broadphase/projected_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "broadphase_fixtures.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {
namespace {

using namespace viper::testing;

// Builds the projected-grid lists of a cloud and checks them against the reference.
std::size_t check_scene(const Cloud& cloud, float skin, Float3 min, Float3 max) {
    DeviceCloud device(cloud);
    ProjectedGrid grid(test_context());
    grid.build(device.particles(), settings_for(cloud, skin, min, max));
    return expect_same_lists(cloud, skin, read_lists(grid, cloud.size()), "projected_grid");
}

TEST(ProjectedGrid, ParticleCountsAroundWordAndGroupBoundaries) {
    // 32 particles fill one word, 128 one counter group: the counts just below, at and above
    // exercise the last partial word and group. Packing 0.3 so every size has pairs.
    for (const std::size_t n : {1, 31, 32, 33, 127, 128, 129}) {
        const double side = side_for_packing(n, 0.5, 0.3);
        const auto cloud = random_cloud(n, side, 0.5, 0.5, 100 + n);
        const float s = static_cast<float>(side);
        EXPECT_EQ(check_scene(cloud, 0.2f, {0, 0, 0}, {s, s, s}) > 0, n > 1) << n << " particles";
    }
}

TEST(ProjectedGrid, DenseLatticeFindsFaceAndEdgeNeighbours) {
    // Simple cubic, spacing 0.98, R = 0.5, skin 0.4: cutoff 1.4 takes the 6 face neighbours
    // (0.98) and the 12 edge neighbours (1.386, 1% inside), not the corners (1.697). The edge
    // neighbours sit in diagonal plane cells, which the generic lattice (faces only) never needs.
    Cloud cloud;
    for (int z = 0; z < 12; ++z)
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) {
                cloud.centres.push_back({0.5 + 0.98 * x, 0.5 + 0.98 * y, 0.5 + 0.98 * z});
                cloud.radii.push_back(0.5);
            }
    DeviceCloud device(cloud);
    ProjectedGrid grid(test_context());
    grid.build(device.particles(), settings_for(cloud, 0.4f, {0, 0, 0}, {12, 12, 12}));
    const auto lists = read_lists(grid, cloud.size());
    expect_same_lists(cloud, 0.4, lists, "lattice");
    EXPECT_EQ(lists[(6 * 12 + 6) * 12 + 6].size(), 18u);  // an inner site
    EXPECT_EQ(grid.stats().max_neighbours, 18u);
}

TEST(ProjectedGrid, HugeAndNaNCentresAreClampedOrIgnored) {
    // The grid covers [0, 5]^3 but the cloud fills [0, 10]^3: outside centres are clamped into
    // the border cells. A few are far outside (1e30, also in a pair) or NaN, which is nobody's
    // neighbour.
    auto cloud = random_cloud(2000, 10.0, 0.5, 0.5, 13);
    cloud.centres[3] = {-1e30, 2, 2};
    cloud.centres[4] = {-1e30, 2, 2.5};  // distance 0.5 from 3 (both hi parts exact)
    cloud.centres[5] = {1e30, 1e30, -1e30};
    cloud.centres[6] = {std::numeric_limits<double>::quiet_NaN(), 1, 1};
    cloud.centres[7] = {1, 1, 1};  // near where a NaN would land if it counted as 0
    EXPECT_GT(check_scene(cloud, 0.f, {0, 0, 0}, {5, 5, 5}), 0u);
}

// Every group counter equals the number of set bits in its words (xy and xz planes).
void expect_counters_match_bits(const ProjectedGrid& grid, ProjectedPlane plane) {
    const auto bits = grid.download_plane_bits(plane);
    const auto counters = grid.download_plane_counters(plane);
    const auto f = projected_grid_footprint(grid.grid());
    const std::size_t rows = counters.size() / f.groups_per_cell;
    std::size_t mismatches = 0;
    for (std::size_t row = 0; row < rows; ++row)
        for (std::size_t g = 0; g < f.groups_per_cell; ++g) {
            std::uint32_t set = 0;
            for (std::size_t w = g * 4; w < std::min<std::size_t>(g * 4 + 4, f.words_per_cell); ++w)
                set += std::popcount(bits[row * f.words_per_cell + w]);
            mismatches += set != counters[row * f.groups_per_cell + g];
        }
    EXPECT_EQ(mismatches, 0u);
}

TEST(ProjectedGrid, EachParticleIsInItsCellAndTheEightAroundItInEveryPlane) {
    // The structure itself, against a CPU construction (the lists alone cannot show a superset:
    // the distance test would hide extra bits). Centres fill [-1, 11]^3 over a grid on
    // [0, 10]^3, so border cells also take the clamped outsiders.
    const auto cloud = random_cloud(700, 12.0, 0.5, 0.5, 43, -1.0);
    DeviceCloud device(cloud);
    ProjectedGrid grid(test_context());
    grid.build(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {10, 10, 10}));
    const auto& g = grid.grid();
    const int size[3] = {int(g.cells_x), int(g.cells_y), int(g.cells_z)};
    const auto cells = grid.download_cells();
    ASSERT_EQ(cells.size(), 4u * 700);
    // Each centre's cell is floor((x - origin) / cell_size), clamped; the device computes it in
    // float, so a centre within 1e-5 cell of a face may fall on either side.
    for (std::size_t i = 0; i < 700; ++i)
        for (int a = 0; a < 3; ++a) {
            const double scaled = (cloud.centres[i][a] - g.origin.s[a]) / g.cell_size;
            const int expected = std::clamp(int(std::floor(scaled)), 0, size[a] - 1);
            const double to_face = std::abs(scaled - std::round(scaled));
            EXPECT_TRUE(int(cells[4 * i + a]) == expected || to_face < 1e-5)
                << "particle " << i << " axis " << a;
        }
    // Bit i of plane cell (a, b) is set iff particle i's projected cell is within +-1 of it.
    const auto f = projected_grid_footprint(g);
    struct Plane {
        ProjectedPlane plane;
        int u, v;  // the axes it keeps
    };
    for (const auto [plane, u, v] :
         {Plane{ProjectedPlane::xy, 0, 1}, Plane{ProjectedPlane::xz, 0, 2},
          Plane{ProjectedPlane::yz, 1, 2}}) {
        std::vector<std::uint32_t> bits(std::size_t(size[u]) * size[v] * f.words_per_cell);
        std::vector<std::uint32_t> counters(std::size_t(size[u]) * size[v] * f.groups_per_cell);
        for (std::uint32_t i = 0; i < 700; ++i)
            for (int b = int(cells[4 * i + v]) - 1; b <= int(cells[4 * i + v]) + 1; ++b)
                for (int a = int(cells[4 * i + u]) - 1; a <= int(cells[4 * i + u]) + 1; ++a) {
                    if (a < 0 || b < 0 || a >= size[u] || b >= size[v])
                        continue;
                    const std::size_t row = std::size_t(b) * size[u] + a;
                    bits[row * f.words_per_cell + i / 32] |= 1u << (i % 32);
                    ++counters[row * f.groups_per_cell + i / 128];
                }
        if (plane != ProjectedPlane::yz) {
            EXPECT_EQ(grid.download_plane_bits(plane), bits);
        }
        EXPECT_EQ(grid.download_plane_counters(plane), counters);
    }
}

TEST(ProjectedGrid, IncrementalUpdateEqualsAFullRebuildWordForWord) {
    // 300 rounds of moves on 700 particles in [0, 10]^3 (cells of ~1): every round most move a
    // little (<= 0.15, some crossing a cell face), 3% jump up to 4 cells, 2% leave the bounds
    // (up to 5 outside, later pulled back in). The incrementally updated structure must equal,
    // word for word, one rebuilt from scratch at the same positions.
    constexpr std::size_t kCount = 700;  // 22 words: a partial word and a partial group
    constexpr int kRounds = 300;
    auto cloud = random_cloud(kCount, 10.0, 0.3, 0.5, 29);
    const auto settings = settings_for(cloud, 0.1f, {0, 0, 0}, {10, 10, 10});
    std::mt19937_64 random(31);
    auto uniform = [&](double a, double b) { return a + (b - a) * uniform01(random); };
    DeviceCloud device(cloud);
    ProjectedGrid incremental(test_context());
    ProjectedGrid scratch(test_context());
    incremental.build(device.particles(), settings);
    std::uint64_t moved = 0;
    for (int round = 1; round <= kRounds; ++round) {
        for (auto& centre : cloud.centres) {
            const double kind = uniform01(random);
            for (int c = 0; c < 3; ++c) {
                if (kind < 0.02)
                    centre[c] = uniform(-5, 15);
                else if (kind < 0.05)
                    centre[c] += uniform(-4, 4);
                else
                    centre[c] += uniform(-0.15, 0.15);
                if (centre[c] < -6 || centre[c] > 16)  // keep wanderers near the region
                    centre[c] = uniform(0, 10);
            }
        }
        const auto& particles = device.upload(cloud);
        incremental.build(particles, settings);
        moved += incremental.last_moved();
        ASSERT_LT(incremental.last_moved(), kCount) << "round " << round;
        scratch.rebuild_from_scratch(particles, settings);
        for (const auto plane : {ProjectedPlane::xy, ProjectedPlane::xz})
            ASSERT_EQ(incremental.download_plane_bits(plane), scratch.download_plane_bits(plane))
                << "round " << round;
        for (const auto plane : {ProjectedPlane::xy, ProjectedPlane::xz, ProjectedPlane::yz})
            ASSERT_EQ(incremental.download_plane_counters(plane),
                      scratch.download_plane_counters(plane))
                << "round " << round;
        if (round % 100 == 0) {
            const auto lists = read_lists(incremental, kCount);
            EXPECT_EQ(lists, read_lists(scratch, kCount));
            EXPECT_GT(expect_same_lists(cloud, 0.1, lists, "incremental"), 0u);
        }
    }
    EXPECT_EQ(incremental.incremental_updates(), std::uint64_t{kRounds});
    EXPECT_EQ(scratch.incremental_updates(), 0u);
    // The scene really moves particles between cells, but not all of them each round.
    EXPECT_GT(moved, std::uint64_t{kRounds} * kCount / 20);
    expect_counters_match_bits(incremental, ProjectedPlane::xy);
    expect_counters_match_bits(incremental, ProjectedPlane::xz);
}

TEST(ProjectedGrid, ANewParticleCountOrRegionRebuildsFromScratch) {
    auto cloud = random_cloud(500, 8.0, 0.5, 0.5, 37);
    DeviceCloud device(cloud);
    ProjectedGrid grid(test_context());
    grid.build(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {8, 8, 8}));
    grid.build(device.upload(cloud), settings_for(cloud, 0.f, {0, 0, 0}, {8, 8, 8}));
    EXPECT_EQ(grid.incremental_updates(), 1u);
    EXPECT_EQ(grid.last_moved(), 0u);  // nothing moved: nothing touched
    cloud.centres.push_back({4, 4, 4});
    cloud.radii.push_back(0.5);
    grid.build(device.upload(cloud), settings_for(cloud, 0.f, {0, 0, 0}, {8, 8, 8}));
    EXPECT_EQ(grid.incremental_updates(), 1u);
    EXPECT_GT(expect_same_lists(cloud, 0.0, read_lists(grid, 501), "new count"), 0u);
    grid.build(device.upload(cloud), settings_for(cloud, 0.f, {-1, 0, 0}, {8, 8, 8}));
    EXPECT_EQ(grid.incremental_updates(), 1u);
    EXPECT_EQ(grid.grid().cells_x, 9u);
    EXPECT_GT(expect_same_lists(cloud, 0.0, read_lists(grid, 501), "new region"), 0u);
}

TEST(ProjectedGrid, ReportsItsMemory) {
    // 129 particles: 5 words (one partial) and 2 groups per plane cell; [0, 10]^3 with cells of
    // 1.00001 gives 10 x 10 x 10 cells, so each plane has 100 cells.
    const auto cloud = random_cloud(129, 10.0, 0.5, 0.5, 41);
    DeviceCloud device(cloud);
    ProjectedGrid grid(test_context());
    grid.build(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {10, 10, 10}));
    const auto f = projected_grid_footprint(grid.grid());
    EXPECT_EQ(f.words_per_cell, 5u);
    EXPECT_EQ(f.groups_per_cell, 2u);
    EXPECT_EQ(f.xy_bits, 100u * 5 * 4);
    EXPECT_EQ(f.yz_counters, 100u * 2 * 4);
    EXPECT_EQ(grid.download_plane_bits(ProjectedPlane::xz).size() * 4, f.xz_bits);
    EXPECT_EQ(grid.download_plane_counters(ProjectedPlane::yz).size() * 4, f.yz_counters);
    EXPECT_THROW((void)grid.download_plane_bits(ProjectedPlane::yz), Error);
    // Structure + lists (counts and 32 entries per particle) + moved counter + status.
    EXPECT_EQ(grid.memory_bytes(), f.total() + 129u * 4 * 33 + 4 + sizeof(vp_grid_status));
    EXPECT_EQ(grid.stats().device_bytes, grid.memory_bytes());
}

TEST(ProjectedGrid, RefusesABitFieldLargerThanTheDeviceMemory) {
    // A flat 4096 x 4096 x 1 region (2^24 cells, the 3D cell cap) for a million particles would
    // need 2^24 plane cells x 31250 words x 4 bytes = 2.1 TB per plane: more than any device.
    // The refusal must come before anything is allocated and name the sizes.
    constexpr std::uint32_t kCount = 1'000'000;
    auto& buffers = test_context().buffers();
    ParticleBuffers particles;
    particles.position = buffers.create("test position", kCount * sizeof(cl_float4));
    particles.position_low = buffers.create("test position_low", kCount * sizeof(cl_float4));
    particles.radius = buffers.create("test radius", kCount * sizeof(float));
    particles.count = kCount;
    ProjectedGrid grid(test_context());
    try {
        grid.build(particles, {0.5f, 0.f, {0, 0, 0}, {4096, 4096, 1}});
        ADD_FAILURE() << "expected an error";
    } catch (const Error& error) {
        using ::testing::HasSubstr;
        EXPECT_THAT(error.what(), HasSubstr("projected_grid"));
        EXPECT_THAT(error.what(), HasSubstr("4096 x 4096 x 1 cells"));
        EXPECT_THAT(error.what(), HasSubstr("1000000 particles"));
        EXPECT_THAT(error.what(), HasSubstr("uniform_grid"));
    }
    EXPECT_EQ(grid.memory_bytes(), 0u);
    for (const auto id : {particles.position, particles.position_low, particles.radius})
        buffers.destroy(id);
}

}  // namespace
}  // namespace viper
