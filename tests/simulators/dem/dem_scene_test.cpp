// dem_scene_test.cpp — the DEM data-set reader (dem/dem_scene.hpp) through parse_scene: every
// generator's keys, the messages made from the tables of names, the overlap warnings.
#include "libcompute/simulators/dem/dem_scene.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "simulators/scene/scene_errors.hpp"

namespace viper::scene {
namespace {

using ::testing::HasSubstr;

// One data set in a 10 × 20 × 10 box with one material; GROUP is the test's group entry.
std::string box_with_group(const std::string& group) {
    std::string text = R"({ "version": 1, "datasets": [ {
    "name": "box", "parameters": { "dt": 1e-5 },
    "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 } ],
    "domain": { "min": [0, 0, 0], "max": [10, 20, 10] },
    "groups": [ GROUP ] } ] })";
    text.replace(text.find("GROUP"), 5, group);
    return text;
}

using test_support::error_of;

std::string bad_generator_key(const std::string& type) {
    return error_of(box_with_group(R"({ "radius": 0.5, "generator": { "type": ")" + type +
                                   R"(", "colour": 1 } })"));
}

TEST(DemSceneGenerators, EachTypeListsItsOwnAndTheCommonKeys) {
    EXPECT_EQ(bad_generator_key("cubic_lattice"),
              "scene.json: datasets[0].groups[0].generator: unknown key 'colour' (valid keys for "
              "cubic_lattice: angular_velocity, count, max, min, position_jitter, seed, spacing, "
              "type, velocity, velocity_jitter)");
    EXPECT_EQ(bad_generator_key("hexagonal_close_packing"),
              "scene.json: datasets[0].groups[0].generator: unknown key 'colour' (valid keys for "
              "hexagonal_close_packing: angular_velocity, count, max, min, position_jitter, seed, "
              "spacing, type, velocity, velocity_jitter)");
    EXPECT_EQ(bad_generator_key("single"),
              "scene.json: datasets[0].groups[0].generator: unknown key 'colour' (valid keys for "
              "single: angular_velocity, material, orientation, position, radius, seed, type, "
              "velocity, velocity_jitter)");
    EXPECT_EQ(bad_generator_key("list"),
              "scene.json: datasets[0].groups[0].generator: unknown key 'colour' (valid keys for "
              "list: angular_velocity, seed, spheres, type, velocity, velocity_jitter)");
}

TEST(DemSceneGenerators, EveryTypeOfTheTablePlacesSpheres) {
    const Scene scene = parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "cubic_lattice", "max": [2, 2, 2] } },
      { "radius": 0.5, "generator": { "type": "hexagonal_close_packing", "min": [0, 3, 0],
                                      "max": [3, 5, 3] } },
      { "radius": 0.5, "generator": { "type": "random_fill", "min": [5, 5, 5], "count": 4 } },
      { "generator": { "type": "single", "position": [9, 19, 9], "radius": 0.5 } },
      { "radius": 0.5, "generator": { "type": "list",
                                      "spheres": [ { "position": [9, 1, 9] } ] } })"),
                                    "scene.json");
    ASSERT_EQ(scene.reports.size(), 5u);
    const char* types[] = {"cubic_lattice", "hexagonal_close_packing", "random_fill", "single",
                           "list"};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(scene.reports[i].type, types[i]);
        EXPECT_GT(scene.reports[i].placed, 0u) << types[i];
        EXPECT_EQ(scene.reports[i].placed, scene.reports[i].requested) << types[i];
    }
    EXPECT_EQ(scene.reports[0].placed, 8u);  // 2 × 2 × 2 at spacing 1
    EXPECT_GT(scene.reports[2].tries, 0u);   // random_fill counts its tries
}

TEST(DemSceneGenerators, LatticesAndRandomFillNeedTheGroupRadius) {
    for (const char* type : {"cubic_lattice", "hexagonal_close_packing", "random_fill"}) {
        EXPECT_EQ(error_of(box_with_group(R"({ "generator": { "type": ")" + std::string(type) +
                                          R"(", "count": 1 } })")),
                  "scene.json: datasets[0].groups[0]: missing required key 'radius'")
            << type;
    }
}

TEST(DemSceneGenerators, JitteredHexagonalSpacingNamesTheTwoRootThreeReach) {
    EXPECT_THAT(error_of(box_with_group(R"({ "radius": 0.5, "generator": {
                  "type": "hexagonal_close_packing", "spacing": 1, "position_jitter": 0.1 } })")),
                HasSubstr("generator.spacing: must be >= 1.34641 (2 × the largest radius + 2√3 × "
                          "position_jitter) so that spheres do not overlap (got 1)"));
    EXPECT_THAT(error_of(box_with_group(R"({ "radius": 0.5, "generator": {
                  "type": "cubic_lattice", "spacing": 1, "position_jitter": 0.1 } })")),
                HasSubstr("must be >= 1.2 (2 × the largest radius + 2 × position_jitter)"));
}

TEST(DemSceneGenerators, OverlapWarningsAdviseOnlyRandomFill) {
    const Scene placed = parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "single", "position": [1, 1, 1] } },
      { "radius": 0.5, "generator": { "type": "single", "position": [1.5, 1, 1] } })"),
                                     "scene.json");
    ASSERT_EQ(placed.warnings.size(), 1u);
    EXPECT_EQ(placed.warnings[0],
              "scene.json: datasets[0].groups[1]: 1 of 1 spheres overlap spheres placed before "
              "them (largest overlap 0.5)");

    const Scene crowded = parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "random_fill", "max": [1.2, 1.2, 1.2],
                                      "count": 2, "max_tries": 1 } })"),
                                      "scene.json");
    ASSERT_EQ(crowded.warnings.size(), 1u);
    EXPECT_THAT(crowded.warnings[0],
                HasSubstr("; the region is crowded, raise max_tries or enlarge it"));
}

TEST(DemSceneNames, WallsAndProgramsListTheValidNames) {
    EXPECT_EQ(error_of(R"({ "version": 1, "datasets": [ { "name": "a",
                "domain": { "min": [0, 0, 0], "max": [1, 1, 1], "walls": ["up"] } } ] })"),
              "scene.json: datasets[0].domain.walls[0]: unknown wall 'up' (valid: -x, +x, -y, "
              "+y, -z, +z)");
    EXPECT_EQ(error_of(R"({ "version": 1, "datasets": [ { "name": "a" } ],
                "run": { "program": "readable" } })"),
              "scene.json: run.program: unknown program 'readable' (thesis, fused, fast)");
}

TEST(DemSceneParameters, BaseOverridesUseTheSameKeysAsNewDataSets) {
    const std::string expected =
        "unknown key 'gravty' (valid keys for parameters: dt, "
        "external_force, gravity)";
    EXPECT_THAT(error_of(R"({ "version": 1, "datasets": [ { "name": "a",
                "parameters": { "gravty": [0, 0, 0] } } ] })"),
                HasSubstr(expected));
    EXPECT_THAT(error_of(R"({ "version": 1, "datasets": [ { "name": "a" },
                { "name": "b", "base": "a", "parameters": { "gravty": [0, 0, 0] } } ] })"),
                HasSubstr(expected));
}

}  // namespace
}  // namespace viper::scene
