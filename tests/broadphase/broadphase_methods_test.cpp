// Specification: every broad-phase method (broadphase_names()) yields, for every particle,
// exactly the particles within R_i + R_j + skin — the CPU reference's lists, in ascending order —
// on random clouds of three packing fractions, a dense lattice, clustered and polydisperse
// inputs, particles at and beyond the bounds, from 1 to 100k particles; it never truncates.
// Because the lists are canonical, all methods give the same lists entry for entry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "broadphase/neighbour_reference.hpp"
#include "broadphase_fixtures.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {
namespace {

using namespace viper::testing;

class EveryMethod : public ::testing::TestWithParam<std::string> {
  protected:
    std::unique_ptr<Broadphase> method() { return make_broadphase(GetParam(), test_context()); }

    // Builds the lists of `cloud` over [min, max] and checks them against the reference.
    std::size_t check(const Cloud& cloud, float skin, Float3 min, Float3 max,
                      const std::string& label) {
        auto broadphase = method();
        DeviceCloud device(cloud);
        broadphase->build(device.particles(), settings_for(cloud, skin, min, max));
        return expect_same_lists(cloud, skin, read_lists(*broadphase, cloud.size()),
                                 GetParam() + " " + label);
    }
};

TEST_P(EveryMethod, FindsExactlyTheReferencePairsInRandomCloudsOfThreePackingFractions) {
    for (const double phi : {0.05, 0.3, 0.55}) {
        for (const std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{100},
                                    std::size_t{2000}, std::size_t{20000}}) {
            // Two particles in a cube of side 0.5 always touch; a lone one has no neighbours.
            const double side = n <= 2 ? 0.5 : side_for_packing(n, 0.5, phi);
            const auto cloud = random_cloud(n, side, 0.5, 0.5, 42 + n);
            const auto f = static_cast<float>(side);
            const auto pairs = check(cloud, 0.f, {0, 0, 0}, {f, f, f},
                                     "phi " + std::to_string(phi) + " n " + std::to_string(n));
            EXPECT_EQ(pairs > 0, n > 1) << n << " particles at packing " << phi;
        }
    }
}

TEST_P(EveryMethod, HandlesOneHundredThousandParticles) {
    const std::size_t n = 100000;
    const double side = side_for_packing(n, 0.5, 0.3);
    const auto cloud = random_cloud(n, side, 0.5, 0.5, 3);
    const auto f = static_cast<float>(side);
    EXPECT_GT(check(cloud, 0.1f, {0, 0, 0}, {f, f, f}, "100k"), n);
}

TEST_P(EveryMethod, DenseLatticeWithASkin) {
    // Touching spheres (spacing = 2R): with a skin of 0.1 the six face neighbours are in
    // (distance 1 < 1.1) and the edge diagonals out (1.41): no pair sits on the cutoff.
    const auto cloud = lattice_cloud(4096, 5);
    EXPECT_EQ(check(cloud, 0.1f, {0, 0, 0}, {16, 16, 16}, "lattice"), 6u * 4096 - 6u * 16 * 16);
}

TEST_P(EveryMethod, ClusteredParticlesInAFewCellsGrowTheListsInsteadOfDropping) {
    const auto cloud = clustered_cloud(2000, 3, 23);
    auto broadphase = method();
    DeviceCloud device(cloud);
    broadphase->build(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {10, 10, 10}));
    EXPECT_GT(expect_same_lists(cloud, 0.0, read_lists(*broadphase, cloud.size()), GetParam()), 0u);
    EXPECT_GT(broadphase->stats().max_neighbours, 32u) << "the cloud must overflow the lists";
    EXPECT_GE(broadphase->stats().overflow_rebuilds, 1u);
    EXPECT_GE(broadphase->lists().capacity, broadphase->stats().max_neighbours);
}

TEST_P(EveryMethod, PolydisperseRadiiOneToFour) {
    const auto cloud = random_cloud(3000, side_for_packing(3000, 0.3, 0.3), 0.125, 0.5, 11);
    EXPECT_GT(check(cloud, 0.05f, {0, 0, 0}, {12, 12, 12}, "polydisperse"), 0u);
}

TEST_P(EveryMethod, ParticlesAtAndBeyondTheBoundsAreStillFound) {
    // The search covers [0, 5]^3 but the cloud fills [-2, 8]^3: outside centres are clamped into
    // the border cells, and centres exactly on the bounds count too.
    auto cloud = random_cloud(2000, 10.0, 0.5, 0.5, 13, -2.0);
    cloud.centres.push_back({0, 0, 0});
    cloud.centres.push_back({5, 5, 5});
    cloud.radii.insert(cloud.radii.end(), {0.5, 0.5});
    EXPECT_GT(check(cloud, 0.f, {0, 0, 0}, {5, 5, 5}, "outside"), 0u);
}

TEST_P(EveryMethod, FarFromTheOriginTheCompensatedCentresKeepPrecision) {
    const auto cloud = random_cloud(2000, 10.0, 0.5, 0.5, 17, 1000.0);
    EXPECT_GT(check(cloud, 0.f, {1000, 1000, 1000}, {1010, 1010, 1010}, "far"), 0u);
}

TEST_P(EveryMethod, GivesTheSameListsAsBinningEntryForEntry) {
    const auto cloud = random_cloud(5000, side_for_packing(5000, 0.4, 0.3), 0.2, 0.5, 29);
    const auto settings = settings_for(cloud, 0.1f, {0, 0, 0}, {13, 13, 13});
    DeviceCloud device(cloud);
    auto broadphase = method();
    auto binning = make_broadphase("binning", test_context());
    broadphase->build(device.particles(), settings);
    binning->build(device.particles(), settings);
    EXPECT_EQ(read_lists(*broadphase, cloud.size()), read_lists(*binning, cloud.size()));
}

TEST_P(EveryMethod, RebuildsForMovedParticlesAndChangedCounts) {
    auto broadphase = method();
    for (const std::size_t n : {std::size_t{3000}, std::size_t{1000}, std::size_t{4000}}) {
        const auto cloud = random_cloud(n, 12.0, 0.5, 0.5, 31 + n);
        DeviceCloud device(cloud);
        broadphase->build(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {12, 12, 12}));
        EXPECT_GT(expect_same_lists(cloud, 0.0, read_lists(*broadphase, n), GetParam()), 0u);
    }
    EXPECT_EQ(broadphase->stats().builds, 3u);
    EXPECT_GT(broadphase->stats().device_bytes, 0u);
}

INSTANTIATE_TEST_SUITE_P(Broadphase, EveryMethod, ::testing::ValuesIn(broadphase_names()),
                         [](const auto& test) { return test.param; });

TEST(NeighbourReference, CellListsEqualTheBruteForce) {
    for (const double skin : {0.0, 0.2}) {
        const auto cloud = random_cloud(3000, 9.0, 0.125, 0.5, 37);
        EXPECT_EQ(reference::cell_list_neighbours(cloud.centres, cloud.radii, skin),
                  reference::brute_force_neighbours(cloud.centres, cloud.radii, skin));
    }
}

TEST(Broadphase, UnknownNameListsTheKnownMethods) {
    try {
        (void)make_broadphase("octree", test_context());
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("octree"));
        for (const auto& name : broadphase_names())
            EXPECT_THAT(error.what(), ::testing::HasSubstr(name));
    }
    for (const auto& name : broadphase_names())
        EXPECT_EQ(make_broadphase(name, test_context())->name(), name);
}

}  // namespace
}  // namespace viper
