// Specification: add objects (thesis §6.6) — random free positions in the domain, the least
// intersecting of max_tries when there is no room, the group's defaults with a consistent
// mass, determinism, and the count spread over the types.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/steering/operations.hpp"
#include "operations_support.hpp"

namespace viper::steering {
namespace {

using ::testing::HasSubstr;
using testing::random_dem;

Applied apply(DataSet& set, const Command& command) {
    OperationState state;
    return apply_to_data(set, command, state);
}

// The largest r_i + r_j − d_ij of object `i` against every other sphere of the group, brute
// force, with the float positions stored.
double worst_overlap(const ObjectGroup& g, std::size_t i) {
    const auto& x = g.attribute("position");
    const auto& r = g.attribute("radius");
    double worst = 0;
    for (std::size_t j = 0; j < g.size(); ++j) {
        if (j == i)
            continue;
        const Float3 a = x.at<Float3>(i), b = x.at<Float3>(j);
        const double d = std::hypot(double(a.x) - b.x, double(a.y) - b.y, double(a.z) - b.z);
        worst = std::max(worst, double(r.at<float>(i)) + r.at<float>(j) - d);
    }
    return worst;
}

TEST(AddObjects, WithRoomEveryNewSphereIsFreeInsideTheDomainWithItsDefaults) {
    DataSets sets;
    auto& set = random_dem(sets, 2000, 1, 4, 30);  // 2000 spheres of R <= 0.5 in a 30³ box
    auto& spheres = set.group(dem::kSpheres);
    const auto applied = apply(set, AddObjects{.type = "sphere", .count = 200, .seed = 5});
    EXPECT_EQ(applied.reply, "added 200 spheres");
    EXPECT_EQ(applied.resized_groups, std::vector<std::string>{dem::kSpheres});
    ASSERT_EQ(spheres.size(), 2200u);
    // The mass dem::add_sphere gives a sphere of the default radius and material.
    DataSets reference_sets;
    auto& reference = random_dem(reference_sets, 0, 1, 4, 30);
    const auto k = dem::add_sphere(reference, dem::Sphere{.radius = 0.5});
    const float mass = reference.group(dem::kSpheres).attribute("mass").at<float>(k);
    for (std::size_t i = 2000; i < 2200; ++i) {
        EXPECT_LE(worst_overlap(spheres, i), 0.0) << i;
        const Float3 x = spheres.attribute("position").at<Float3>(i);
        for (float c : {x.x, x.y, x.z}) {  // inset by the radius 0.5
            EXPECT_GE(c, 0.5f);
            EXPECT_LE(c, 29.5f);
        }
        EXPECT_EQ(spheres.attribute("position_low").at<Float3>(i), Float3{});
        EXPECT_EQ(spheres.attribute("radius").at<float>(i), 0.5f);
        EXPECT_EQ(spheres.attribute("mass").at<float>(i), mass);
        EXPECT_EQ(spheres.attribute("velocity").at<Float3>(i), Float3{});
        EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(i), 0u);
        EXPECT_EQ(spheres.attribute(kSelectionAttribute).at<std::uint32_t>(i), 0u);
    }
}

TEST(AddObjects, TheSameSeedGivesTheSamePositions) {
    const auto positions = [](std::uint64_t seed) {
        DataSets sets;
        auto& set = random_dem(sets, 100, 2, 4, 20);
        apply(set, AddObjects{.type = "sphere", .count = 20, .seed = seed});
        const auto& x = set.group(dem::kSpheres).attribute("position");
        return std::vector<Float3>(x.values<Float3>().begin() + 100, x.values<Float3>().end());
    };
    EXPECT_EQ(positions(3), positions(3));
    EXPECT_NE(positions(3), positions(4));
}

// A box packed so that no position is free: every new sphere overlaps, and with more tries
// (the same seed draws the same first candidates) the overlap taken never grows.
TEST(AddObjects, WhenFullTheLeastIntersectingOfTheTriesIsTaken) {
    const auto overlap_with = [](std::uint32_t tries) {
        DataSets sets;
        dem::StepParameters p;
        p.domain_min = {0, 0, 0};
        p.domain_max = {4, 4, 4};
        auto& set = dem::make_dem_data_set(sets.add("full"), p);
        dem::add_material(set, {});
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                for (int k = 0; k < 4; ++k)
                    dem::add_sphere(
                        set, dem::Sphere{.position = {i + 0.5, j + 0.5, k + 0.5}, .radius = 0.5});
        const auto applied =
            apply(set, AddObjects{.type = "sphere", .count = 1, .seed = 9, .max_tries = tries});
        EXPECT_THAT(applied.reply, HasSubstr("1 overlap others: no free place in"));
        return worst_overlap(set.group(dem::kSpheres), 64);
    };
    double previous = overlap_with(1);
    EXPECT_GT(previous, 0);
    for (std::uint32_t tries : {2u, 4u, 16u, 64u, 256u}) {
        const double overlap = overlap_with(tries);
        EXPECT_LE(overlap, previous) << tries;
        previous = overlap;
    }
    // Many tries find the holes between the lattice's spheres: far less than a full overlap.
    EXPECT_LT(previous, 0.5);
}

TEST(AddObjects, SphParticlesGetTheParticleOfTheParameters) {
    DataSet set("fluid");
    auto fluid = sph::fluid_for_spacing(0.01, 10);
    fluid.domain_min = {0, 0, 0};
    fluid.domain_max = {0.2, 0.2, 0.2};
    sph::make_sph_data_set(set, fluid);
    sph::add_lattice_block(set, {0, 0, 0}, {0.2, 0.05, 0.2}, 0.01);
    const std::size_t before = set.group(sph::kFluid).size();
    apply(set, AddObjects{.type = "sph_particle", .count = 10, .seed = 1});
    const auto& g = set.group(sph::kFluid);
    ASSERT_EQ(g.size(), before + 10);
    const auto& p = set.parameters();
    for (std::size_t i = before; i < g.size(); ++i) {
        EXPECT_EQ(g.attribute("mass").at<float>(i), p.as<float>("particle_mass"));
        EXPECT_EQ(g.attribute("radius").at<float>(i), 0.5f * p.as<float>("smoothing_length"));
        EXPECT_EQ(g.attribute("density").at<float>(i), p.as<float>("rest_density"));
        EXPECT_LE(worst_overlap(g, i), 0.0);
    }
}

TEST(AddObjects, ObjectsSpreadOverTheTypesThatCanBeAdded) {
    DataSets sets;
    auto& set = random_dem(sets, 10, 3, 4, 20);
    sph::add_fluid_group(set, "fluid");
    const auto applied = apply(set, AddObjects{.count = 5, .seed = 2});
    EXPECT_EQ(set.group(dem::kSpheres).size(), 13u);
    EXPECT_EQ(set.group("fluid").size(), 2u);
    EXPECT_EQ(applied.resized_groups, (std::vector<std::string>{dem::kSpheres, "fluid"}));
    EXPECT_EQ(applied.reply, "added 3 spheres, 2 sph_particles");
}

TEST(AddObjects, RefusesWhatCannotBeAddedAndChangesNothing) {
    DataSets sets;
    auto& set = random_dem(sets, 10, 4);
    const auto fails = [&](const AddObjects& add, const std::string& words) {
        try {
            apply(set, add);
            ADD_FAILURE() << "no error for " << words;
        } catch (const Error& e) {
            EXPECT_THAT(e.what(), HasSubstr(words));
        }
        EXPECT_EQ(set.group(dem::kSpheres).size(), 10u);
    };
    fails(AddObjects{.type = "plane", .count = 1}, "no type 'plane' here (sphere)");
    fails(AddObjects{.type = "sphere", .count = 0}, "at least 1");
    fails(AddObjects{.type = "sphere", .count = 1'000'000'000}, "at most 10000000");
    fails(AddObjects{.type = "sphere", .count = 1'000'000, .max_tries = 4'000'000'000u},
          "1000000 objects × 4000000000 tries are more than the 1000000000 tries");
    DataSets unbounded;
    auto& empty = dem::make_dem_data_set(unbounded.add("open"), {});  // domain ±1e30, no spheres
    dem::add_material(empty, {});
    EXPECT_THROW(apply(empty, AddObjects{.type = "sphere", .count = 1}), Error);
}

TEST(AddObjects, AnUnboundedDomainPlacesAmongTheExistingObjects) {
    DataSets sets;
    auto& set = dem::make_dem_data_set(sets.add("open"), {});
    dem::add_material(set, {});
    dem::add_sphere(set, dem::Sphere{.position = {10, 10, 10}, .radius = 0.5});
    dem::add_sphere(set, dem::Sphere{.position = {20, 20, 20}, .radius = 0.5});
    apply(set, AddObjects{.type = "sphere", .count = 3, .seed = 1});
    const auto& x = set.group(dem::kSpheres).attribute("position");
    for (std::size_t i = 2; i < 5; ++i)
        for (float c : {x.at<Float3>(i).x, x.at<Float3>(i).y, x.at<Float3>(i).z}) {
            EXPECT_GE(c, 10.f);  // the box [9.5, 20.5]³ inset by 0.5
            EXPECT_LE(c, 20.f);
        }
}

}  // namespace
}  // namespace viper::steering
