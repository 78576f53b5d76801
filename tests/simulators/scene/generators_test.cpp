// generators_test.cpp — the sphere generators of scenes: lattices, hexagonal close packing and
// the random insertion of thesis §6.6, and their determinism under a seed.
#include "libcompute/simulators/scene/generators.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/contact_estimates.hpp"

namespace viper::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

double distance(const Double3& a, const Double3& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Smallest r_i + r_j − d over all pairs, by brute force (the reference for the grid).
double brute_force_max_overlap(const std::vector<Ball>& balls) {
    double worst = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < balls.size(); ++i) {
        for (std::size_t j = i + 1; j < balls.size(); ++j) {
            worst = std::max(worst, balls[i].radius + balls[j].radius -
                                        distance(balls[i].centre, balls[j].centre));
        }
    }
    return worst;
}

bool inside(const Ball& ball, const Region& region) {
    for (int a = 0; a < 3; ++a) {
        if (ball.centre[a] - ball.radius < region.min[a] - 1e-12 ||
            ball.centre[a] + ball.radius > region.max[a] + 1e-12) {
            return false;
        }
    }
    return true;
}

// ---- Random ----

TEST(Random, SameSeedSameSequenceAndUniformInUnitInterval) {
    Random a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.uniform();
        EXPECT_EQ(x, b.uniform());
        EXPECT_GE(x, 0.0);
        EXPECT_LT(x, 1.0);
        differs = differs || x != c.uniform();
    }
    EXPECT_TRUE(differs);
}

TEST(Random, TheSequenceIsFixedAcrossPlatforms) {
    // std::mt19937_64's 10000th output is fixed by the C++ standard; our mapping keeps 53 bits.
    Random random(5489);
    for (int i = 0; i < 9999; ++i) {
        random.next();
    }
    EXPECT_EQ(random.next(), 9981545732273789042ULL);
    Random mapped(5489);
    EXPECT_EQ(mapped.uniform(), static_cast<double>(14514284786278117030ULL >> 11) * 0x1.0p-53);
}

TEST(Random, StreamsOfOneSeedAreIndependent) {
    Random radii = Random::stream(1, 1);
    Random positions = Random::stream(1, 2);
    EXPECT_NE(radii.next(), positions.next());
    Random again = Random::stream(1, 1);
    Random radii_again = Random::stream(1, 1);
    EXPECT_EQ(again.next(), radii_again.next());
}

TEST(RadiusRange, SamplesLieInTheRangeAndAreFloats) {
    Random random(7);
    const RadiusRange range{0.4, 0.6};
    double lowest = 1, highest = 0;
    for (int i = 0; i < 10000; ++i) {
        const double r = range.sample(random);
        EXPECT_GE(r, 0.4 - 1e-7);
        EXPECT_LE(r, 0.6 + 1e-7);
        EXPECT_EQ(r, static_cast<double>(static_cast<float>(r)));
        lowest = std::min(lowest, r);
        highest = std::max(highest, r);
    }
    EXPECT_LT(lowest, 0.41);
    EXPECT_GT(highest, 0.59);
    EXPECT_EQ((RadiusRange{0.5, 0.5}.sample(random)), 0.5);
}

// ---- cubic lattice ----

TEST(CubicLattice, FillsTheRegionAtTheSpacingFromTheCorner) {
    const Region region{{0, 0, 0}, {10, 5, 4}};
    const auto points = cubic_lattice(region, 1.0, 0.5);
    // Centres in [0.5, 9.5] × [0.5, 4.5] × [0.5, 3.5]: 10 × 5 × 4.
    ASSERT_EQ(points.size(), 200u);
    EXPECT_EQ(points.front(), (Double3{0.5, 0.5, 0.5}));
    EXPECT_EQ(points[1], (Double3{1.5, 0.5, 0.5}));   // x fastest
    EXPECT_EQ(points[10], (Double3{0.5, 0.5, 1.5}));  // then z
    EXPECT_EQ(points[40], (Double3{0.5, 1.5, 0.5}));  // then y: layers from the bottom
    EXPECT_EQ(points.back(), (Double3{9.5, 4.5, 3.5}));
    std::set<Double3> unique(points.begin(), points.end());
    EXPECT_EQ(unique.size(), points.size());
    for (const Double3& p : points) {
        for (int a = 0; a < 3; ++a) {
            const double steps = p[a] - 0.5;
            EXPECT_DOUBLE_EQ(steps, std::round(steps));
            EXPECT_GE(p[a] - 0.5, region.min[a] - 1e-12);
            EXPECT_LE(p[a] + 0.5, region.max[a] + 1e-12);
        }
    }
}

TEST(CubicLattice, MaxCountTakesTheLowestLayersFirst) {
    const auto points = cubic_lattice({{0, 0, 0}, {4, 4, 4}}, 1.0, 0.5, 20);
    ASSERT_EQ(points.size(), 20u);
    for (const Double3& p : points) {
        EXPECT_LE(p[1], 1.5);  // 16 per layer: layers 0 and 1
    }
}

TEST(CubicLattice, ARegionTooSmallOrTooLargeIsAnError) {
    EXPECT_THAT(
        [] {
            cubic_lattice({{0, 0, 0}, {0.5, 1, 1}}, 1.0, 0.5);
        },
        ThrowsMessage<Error>(HasSubstr("too small for a sphere of radius 0.5")));
    EXPECT_THAT(
        [] {
            cubic_lattice({{0, 0, 0}, {1e4, 1e4, 1e4}}, 1.0, 0.5);
        },
        ThrowsMessage<Error>(HasSubstr("more than the limit")));
    // With a count the region may be as large as it likes.
    EXPECT_EQ(cubic_lattice({{0, 0, 0}, {1e4, 1e4, 1e4}}, 1.0, 0.5, 10).size(), 10u);
}

// ---- hexagonal close packing ----

TEST(HexagonalClosePacking, EverySphereTouchesItsNeighboursAtTwiceTheRadius) {
    const double radius = 0.5;
    const Region region{{0, 0, 0}, {8, 8, 8}};
    const auto points = hexagonal_close_packing(region, 2 * radius, radius);
    ASSERT_GT(points.size(), 100u);
    // No two centres closer than 2R; every sphere has a neighbour at exactly 2R; interior
    // spheres have exactly 12 (the kissing number of close packing).
    std::size_t interior = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        int touching = 0;
        for (std::size_t j = 0; j < points.size(); ++j) {
            if (i == j) {
                continue;
            }
            const double d = distance(points[i], points[j]);
            nearest = std::min(nearest, d);
            touching += std::abs(d - 2 * radius) < 1e-9 ? 1 : 0;
        }
        EXPECT_NEAR(nearest, 2 * radius, 1e-9) << "sphere " << i;
        bool deep = true;
        for (int a = 0; a < 3; ++a) {
            deep = deep && points[i][a] > 2.2 && points[i][a] < 5.8;
        }
        if (deep) {
            ++interior;
            EXPECT_EQ(touching, 12) << "sphere " << i;
        }
        EXPECT_TRUE(inside({points[i], radius}, region));
    }
    EXPECT_GT(interior, 10u);
}

TEST(HexagonalClosePacking, LayersAreStackedAlongYAtSqrtTwoThirdsOfTheDistance) {
    const auto points = hexagonal_close_packing({{0, 0, 0}, {6, 6, 6}}, 1.0, 0.5);
    std::set<double> heights;
    for (const Double3& p : points) {
        heights.insert(p[1]);
    }
    ASSERT_GE(heights.size(), 3u);
    auto it = heights.begin();
    const double first = *it++;
    EXPECT_NEAR(*it - first, std::sqrt(2.0 / 3.0), 1e-12);
}

TEST(HexagonalClosePacking, ApproachesTheClosePackingDensity) {
    // In a large box the number of spheres per volume tends to √2 / d³ (packing fraction 0.7405).
    const double d = 1.0;
    const auto points = hexagonal_close_packing({{0, 0, 0}, {30, 30, 30}}, d, 0.5);
    const double room = 29.0;  // centres span [0.5, 29.5]
    const double expected = std::sqrt(2.0) * room * room * room / (d * d * d);
    EXPECT_NEAR(static_cast<double>(points.size()) / expected, 1.0, 0.12);
}

// ---- OverlapGrid ----

TEST(OverlapGrid, AgreesWithBruteForce) {
    Random random(3);
    OverlapGrid grid(0.6);
    std::vector<Ball> balls;
    for (int i = 0; i < 300; ++i) {
        const Ball ball{{random.uniform(0, 10), random.uniform(0, 10), random.uniform(0, 10)},
                        random.uniform(0.2, 0.6)};
        double expected = -std::numeric_limits<double>::infinity();
        for (const Ball& other : balls) {
            const double overlap = ball.radius + other.radius - distance(ball.centre, other.centre);
            expected = std::max(expected, overlap);
        }
        const double got = grid.max_overlap(ball);
        if (expected > 0) {
            EXPECT_NEAR(got, expected, 1e-12) << "ball " << i;
        } else {
            EXPECT_LE(got, 0.0) << "ball " << i;
        }
        grid.insert(ball);
        balls.push_back(ball);
    }
}

// ---- random fill ----

TEST(RandomFill, PlacesEverySphereInsideWithoutOverlap) {
    const Region region{{0, 0, 0}, {20, 20, 20}};
    const FillResult fill = random_fill(region, 2000, {0.4, 0.6}, 100, 1);
    ASSERT_EQ(fill.balls.size(), 2000u);
    EXPECT_EQ(fill.placed_with_overlap, 0u);
    EXPECT_EQ(fill.max_overlap, 0.0);
    EXPECT_GE(fill.tries, 2000u);
    EXPECT_LE(brute_force_max_overlap(fill.balls), 0.0);
    for (const Ball& ball : fill.balls) {
        EXPECT_TRUE(inside(ball, region));
        EXPECT_GE(ball.radius, 0.4 - 1e-7);
        EXPECT_LE(ball.radius, 0.6 + 1e-7);
    }
}

// Radii are stored as float: 0.3 becomes 0.300000012, above the range's 0.3. The fill's overlap
// grid is sized for the rounded radius (it refused such a group before).
TEST(RandomFill, TakesRadiiThatRoundUpToFloat) {
    ASSERT_GT(double(0.3f), 0.3);
    const Region region{{0, 0, 0}, {4, 6, 4}};
    const FillResult fill = random_fill(region, 60, {0.3, 0.3}, 100, 5);
    ASSERT_EQ(fill.balls.size(), 60u);
    EXPECT_EQ(fill.placed_with_overlap, 0u);
    EXPECT_LE(brute_force_max_overlap(fill.balls), 0.0);
    for (const Ball& ball : fill.balls)
        EXPECT_EQ(ball.radius, double(0.3f));
}

TEST(RandomFill, IsDeterministicForASeed) {
    const Region region{{-5, 0, 3}, {5, 10, 13}};
    const FillResult a = random_fill(region, 500, {0.3, 0.5}, 50, 99);
    const FillResult b = random_fill(region, 500, {0.3, 0.5}, 50, 99);
    const FillResult c = random_fill(region, 500, {0.3, 0.5}, 50, 100);
    ASSERT_EQ(a.balls.size(), b.balls.size());
    for (std::size_t i = 0; i < a.balls.size(); ++i) {
        EXPECT_EQ(a.balls[i].centre, b.balls[i].centre);
        EXPECT_EQ(a.balls[i].radius, b.balls[i].radius);
    }
    EXPECT_NE(a.balls[0].centre, c.balls[0].centre);
    EXPECT_EQ(a.tries, b.tries);
}

TEST(RandomFill, AvoidsExistingSpheres) {
    std::vector<Ball> existing;
    for (const Double3& p : cubic_lattice({{0, 0, 0}, {10, 10, 10}}, 2.0, 0.5)) {
        existing.push_back({p, 0.5});
    }
    const FillResult fill =
        random_fill({{0, 0, 0}, {10, 10, 10}}, 200, {0.4, 0.4}, 200, 5, existing);
    EXPECT_EQ(fill.placed_with_overlap, 0u);
    std::vector<Ball> all = existing;
    all.insert(all.end(), fill.balls.begin(), fill.balls.end());
    EXPECT_LE(brute_force_max_overlap(all), 0.0);
}

TEST(RandomFill, AfterMaxTriesTakesTheLeastOverlappingPositionAndCountsIt) {
    // 100 spheres of volume 0.52 in a 4³ box (packing fraction 0.82) cannot all fit.
    const FillResult fill = random_fill({{0, 0, 0}, {4, 4, 4}}, 100, {0.5, 0.5}, 20, 1);
    ASSERT_EQ(fill.balls.size(), 100u);
    EXPECT_GT(fill.placed_with_overlap, 0u);
    EXPECT_LT(fill.placed_with_overlap, 100u);
    EXPECT_GT(fill.max_overlap, 0.0);
    EXPECT_LE(fill.max_overlap, 1.0);  // never more than a diameter
    EXPECT_LE(fill.tries, 100u * 20u);
    EXPECT_NEAR(brute_force_max_overlap(fill.balls), fill.max_overlap, 1e-12);
}

TEST(RandomFill, MaxTriesOneKeepsTheFirstPosition) {
    const FillResult fill = random_fill({{0, 0, 0}, {3, 3, 3}}, 50, {0.5, 0.5}, 1, 2);
    EXPECT_EQ(fill.tries, 50u);
}

TEST(RandomFill, IsFastForTensOfThousands) {
    // An O(n²) search would take minutes here; the grid makes it a fraction of a second.
    // Packing fraction 0.26: random insertion needs up to ~1000 tries near the end.
    const FillResult fill = random_fill({{0, 0, 0}, {40, 40, 40}}, 30000, {0.45, 0.55}, 1000, 3);
    EXPECT_EQ(fill.balls.size(), 30000u);
    EXPECT_EQ(fill.placed_with_overlap, 0u);
}

TEST(RandomFill, ARegionNarrowerThanADiameterIsAnError) {
    EXPECT_THAT(
        [] {
            random_fill({{0, 0, 0}, {0.8, 10, 10}}, 1, {0.5, 0.5}, 10, 1);
        },
        ThrowsMessage<Error>(HasSubstr("too small for a sphere of radius 0.5")));
}

// ---- contact estimates ----

// The sizes the memory check uses before generating: the cubic lattice's exactly, the close
// packing's an upper bound within one point per row.
TEST(LatticeSize, CountsThePointsWithoutMakingThem) {
    const Region region{{0, 0, 0}, {10, 7, 5.5}};
    EXPECT_EQ(cubic_lattice_size(region, 1.0, 0.5),
              static_cast<double>(cubic_lattice(region, 1.0, 0.5).size()));
    const double hcp = hexagonal_close_packing_size(region, 1.0, 0.5);
    const double made = static_cast<double>(hexagonal_close_packing(region, 1.0, 0.5).size());
    EXPECT_GE(hcp, made);
    // Room 9 × 6 × 4.5: 10 points per row along x, 6 rows √3/2 apart along z, 8 layers
    // √(2/3) apart along y. Shifted rows hold one point fewer (at most 6 × 8) and the odd
    // layers, shifted along z, one row fewer (at most 4 × 10).
    EXPECT_LE(hcp - made, 6.0 * 8.0 + 4.0 * 10.0);
    // A typo that asks for more than 2^64 points is still a number, not an overflow.
    EXPECT_GT(cubic_lattice_size({{0, 0, 0}, {1e30, 1e30, 1e30}}, 1.0, 0.5), 1e89);
    EXPECT_EQ(cubic_lattice_size(region, 1.0, 6.0), 0.0);  // no room
}

TEST(OverlapGrid, DeepestNamesTheContactRelativeToTheSmallerRadius) {
    OverlapGrid grid(1.0);
    grid.insert({{0, 0, 0}, 1.0});
    grid.insert({{3, 0, 0}, 0.5});
    // 0.25 from the small ball: ξ = 0.25 + 0.5 − 0.25 = 0.5 = 2 × the smaller radius 0.25.
    const auto near_small = grid.deepest({{3.25, 0, 0}, 0.25});
    EXPECT_DOUBLE_EQ(near_small.ratio, 2.0);
    EXPECT_EQ(near_small.index, 1u);
    EXPECT_FALSE(near_small.coincident);
    EXPECT_TRUE(grid.deepest({{0, 0, 0}, 0.5}).coincident);
    EXPECT_LT(grid.deepest({{10, 0, 0}, 0.5}).ratio, 0.0);  // touches none
}

// A region exactly one diameter wide holds a single centre: even with the default options the
// fill never stacks a second sphere on it.
TEST(RandomFill, NeverPlacesCoincidentSpheres) {
    FillOptions options;
    options.extra_tries = 100;
    EXPECT_THAT(
        [&] {
            random_fill({{0, 0, 0}, {1, 1, 1}}, 2, {0.5, 0.5}, 5, 1, {}, options);
        },
        testing::ThrowsMessage<Error>(
            "random_fill: sphere 2 of 2 (radius 0.5) found no position apart from the "
            "other centres in 100 more tries: the region is too crowded (enlarge it or "
            "lower count)"));
}

TEST(RandomFill, KeepsDrawingPastMaxTriesUntilWithinTheOverlapLimit) {
    FillOptions options;
    options.max_overlap_ratio = 0.5;
    std::size_t reported = 0;
    options.on_placed = [&](std::size_t placed) { reported = placed; };
    const FillResult fill = random_fill({{0, 0, 0}, {4, 4, 4}}, 60, {0.5, 0.5}, 1, 3, {}, options);
    ASSERT_EQ(fill.balls.size(), 60u);
    EXPECT_EQ(reported, 60u);
    EXPECT_GT(fill.tries, 60u);  // some spheres needed more than their one try
    EXPECT_GT(fill.placed_with_overlap, 0u);
    // Equal radii 0.5: ξ / R <= 0.5 means ξ <= 0.25.
    EXPECT_LE(brute_force_max_overlap(fill.balls), 0.25 + 1e-12);
}

TEST(ContactEstimates, RestitutionAndContactTimeOfTheSpringDashpot) {
    const double k = 1e9, m_eff = 654.5;
    const double c = damping_for_restitution(k, 0.7, m_eff);
    const ContactEstimate e = estimate_contact(k, c, m_eff);
    EXPECT_NEAR(e.restitution, 0.7, 1e-12);
    EXPECT_NEAR(e.omega_0, std::sqrt(k / m_eff), 1e-9);
    EXPECT_NEAR(e.contact_time, M_PI / (e.omega_0 * std::sqrt(1 - e.zeta * e.zeta)), 1e-15);
    EXPECT_NEAR(e.contact_time, 2.558e-3, 1e-6);  // the default scene's numbers
    EXPECT_NEAR(contact_time(k, 0, m_eff), M_PI * std::sqrt(m_eff / k), 1e-15);
    EXPECT_TRUE(std::isinf(contact_time(1, 1e6, 1)));  // overdamped
    EXPECT_THROW(estimate_contact(0, 1, 1), Error);
}

}  // namespace
}  // namespace viper::scene
