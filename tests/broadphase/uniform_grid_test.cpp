// Specification: the uniform-grid broad phase yields, for every particle, exactly the particles
// within R_i + R_j + skin (the brute-force CPU reference), in ascending order, and grows its
// capacities instead of dropping pairs.
#include "broadphase/uniform_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "broadphase/neighbour_reference.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

struct Cloud {
    std::vector<reference::Centre> centres;
    std::vector<double> radii;
};

// Uniform random centres in a cube of side `side` (seeded; std::mt19937_64 is specified exactly).
Cloud random_cloud(std::size_t n, double side, double r_min, double r_max, std::uint64_t seed,
                   double offset = 0) {
    std::mt19937_64 random(seed);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
    Cloud cloud;
    for (std::size_t i = 0; i < n; ++i) {
        cloud.centres.push_back({offset + side * uniform(), side * uniform(), side * uniform()});
        cloud.radii.push_back(r_min + (r_max - r_min) * uniform());
    }
    return cloud;
}

class UniformGridTest : public ::testing::Test {
  protected:
    ~UniformGridTest() override {
        for (const auto id : {particles_.position, particles_.position_low, particles_.radius})
            if (id != kNoBuffer)
                buffers().destroy(id);
    }
    static BufferManager& buffers() { return testing::test_context().buffers(); }

    // Uploads the cloud as compensated float4 pairs and builds the lists.
    std::vector<std::vector<std::uint32_t>> build(UniformGrid& grid, const Cloud& cloud, float skin,
                                                  Float3 min, Float3 max) {
        const auto n = cloud.centres.size();
        std::vector<cl_float4> hi(n), lo(n);
        std::vector<float> radius(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) {
                const auto [h, l] = dem::split(cloud.centres[i][c]);
                hi[i].s[c] = h;
                lo[i].s[c] = l;
            }
            hi[i].s[3] = lo[i].s[3] = 0;
            radius[i] = static_cast<float>(cloud.radii[i]);
        }
        auto upload = [&](BufferId& id, const char* name, const auto& values) {
            using T = typename std::decay_t<decltype(values)>::value_type;
            id = buffers().create(name, std::max<std::size_t>(n, 1) * sizeof(T));
            buffers().write(id, std::span<const T>(values));
        };
        upload(particles_.position, "test position", hi);
        upload(particles_.position_low, "test position_low", lo);
        upload(particles_.radius, "test radius", radius);
        particles_.count = static_cast<std::uint32_t>(n);
        float max_radius = 0;
        for (const float r : radius)
            max_radius = std::max(max_radius, r);
        grid.build(particles_, {max_radius, skin, min, max});

        const auto& lists = grid.lists();
        std::vector<std::vector<std::uint32_t>> result(n);
        if (n == 0)
            return result;
        const auto counts = buffers().read_all<std::uint32_t>(lists.counts);
        const auto entries = buffers().read_all<std::uint32_t>(lists.neighbours);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_LE(counts[i], lists.capacity) << "list " << i << " was truncated";
            result[i].assign(entries.begin() + i * lists.capacity,
                             entries.begin() + i * lists.capacity + counts[i]);
        }
        return result;
    }

    ParticleBuffers particles_;
};

// Compares with the brute-force lists. Pairs closer to the cutoff than kBorder (relative) may go
// either way: the device decides with float32 differences (relative error ~1e-7 of the
// distance), the reference with doubles.
// Returns the number of reference pairs, so callers can check their scene is not void.
std::size_t expect_same_lists(const Cloud& cloud, double skin,
                              const std::vector<std::vector<std::uint32_t>>& device) {
    constexpr double kBorder = 1e-5;
    const auto expected = reference::brute_force_neighbours(cloud.centres, cloud.radii, skin);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < device.size(); ++i) {
        EXPECT_TRUE(std::is_sorted(device[i].begin(), device[i].end())) << "list " << i;
        auto borderline = [&](std::uint32_t j) {
            double squared = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = cloud.centres[i][c] - cloud.centres[j][c];
                squared += d * d;
            }
            const double cutoff = cloud.radii[i] + cloud.radii[j] + skin;
            return std::abs(std::sqrt(squared) - cutoff) < kBorder * cutoff;
        };
        std::vector<std::uint32_t> missing, extra;
        std::set_difference(expected[i].begin(), expected[i].end(), device[i].begin(),
                            device[i].end(), std::back_inserter(missing));
        std::set_difference(device[i].begin(), device[i].end(), expected[i].begin(),
                            expected[i].end(), std::back_inserter(extra));
        for (const auto j : missing)
            EXPECT_TRUE(borderline(j)) << "pair " << i << "-" << j << " missing";
        for (const auto j : extra)
            EXPECT_TRUE(borderline(j)) << "pair " << i << "-" << j << " extra";
        pairs += expected[i].size();
    }
    return pairs;
}

TEST_F(UniformGridTest, FindsExactlyTheBruteForcePairsInRandomClouds) {
    // Packing fractions ~0.05 and ~0.3 of radius-0.5 spheres in a cube of side 10.
    // A lone particle has no neighbours; two in a cube of side 0.5 always touch.
    for (const std::size_t n :
         {std::size_t{1}, std::size_t{2}, std::size_t{500}, std::size_t{3000}}) {
        UniformGrid grid(testing::test_context());
        const auto cloud = random_cloud(n, n < 100 ? 0.5 : 10.0, 0.5, 0.5, 42 + n);
        const auto pairs =
            expect_same_lists(cloud, 0.0, build(grid, cloud, 0.f, {0, 0, 0}, {10, 10, 10}));
        EXPECT_EQ(pairs > 0, n > 1) << n << " particles";
    }
}

TEST_F(UniformGridTest, SkinWidensTheCutoff) {
    UniformGrid grid(testing::test_context());
    const auto cloud = random_cloud(2000, 10.0, 0.5, 0.5, 7);
    EXPECT_GT(expect_same_lists(cloud, 0.3, build(grid, cloud, 0.3f, {0, 0, 0}, {10, 10, 10})), 0u);
}

TEST_F(UniformGridTest, PolydisperseRadiiOneToFour) {
    UniformGrid grid(testing::test_context());
    const auto cloud = random_cloud(2000, 10.0, 0.125, 0.5, 11);
    EXPECT_GT(expect_same_lists(cloud, 0.0, build(grid, cloud, 0.f, {0, 0, 0}, {10, 10, 10})), 0u);
}

TEST_F(UniformGridTest, ParticlesOutsideTheGridAreStillFound) {
    // The grid covers [0, 5]^3 but the cloud fills [0, 10]^3: outside centres are clamped.
    UniformGrid grid(testing::test_context());
    const auto cloud = random_cloud(2000, 10.0, 0.5, 0.5, 13);
    EXPECT_GT(expect_same_lists(cloud, 0.0, build(grid, cloud, 0.f, {0, 0, 0}, {5, 5, 5})), 0u);
}

TEST_F(UniformGridTest, FarFromTheOriginTheCompensatedCentresKeepPrecision) {
    UniformGrid grid(testing::test_context());
    const auto cloud = random_cloud(2000, 10.0, 0.5, 0.5, 17, 1000.0);
    EXPECT_GT(expect_same_lists(cloud, 0.0, build(grid, cloud, 0.f, {1000, 0, 0}, {1010, 10, 10})),
              0u);
}

TEST_F(UniformGridTest, CrowdedCellsAndLongListsGrowInsteadOfDropping) {
    // 300 small spheres in one cell of a grid sized for radius 0.5: cells hold 8 at first and
    // lists 32, so both must grow.
    UniformGrid grid(testing::test_context());
    auto cloud = random_cloud(300, 0.9, 0.05, 0.05, 19);
    cloud.radii[0] = 0.5;  // sets the cell size
    EXPECT_GT(expect_same_lists(cloud, 0.0, build(grid, cloud, 0.f, {0, 0, 0}, {10, 10, 10})), 0u);
    EXPECT_GE(grid.stats().overflow_rebuilds, 2u);
    EXPECT_GT(grid.grid().cell_capacity, 8u);
    EXPECT_GT(grid.lists().capacity, 32u);
}

TEST(Broadphase, UnknownNameListsTheKnownMethods) {
    try {
        (void)make_broadphase("octree", testing::test_context());
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("octree"));
        EXPECT_THAT(error.what(), ::testing::HasSubstr("uniform_grid"));
    }
    EXPECT_EQ(make_broadphase("uniform_grid", testing::test_context())->name(), "uniform_grid");
}

}  // namespace
}  // namespace viper
