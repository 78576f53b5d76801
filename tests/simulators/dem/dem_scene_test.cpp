// dem_scene_test.cpp — the DEM data-set reader (dem/dem_scene.hpp) through parse_scene: every
// generator's keys, the messages made from the tables of names, the overlap warnings.
#include "libcompute/simulators/dem/dem_scene.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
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
              "single: angular_velocity, material, orientation, position, radius, seed, "
              "separate, type, velocity, velocity_jitter)");
    EXPECT_EQ(bad_generator_key("list"),
              "scene.json: datasets[0].groups[0].generator: unknown key 'colour' (valid keys for "
              "list: angular_velocity, seed, separate, spheres, type, velocity, "
              "velocity_jitter)");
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
      { "radius": 0.5, "generator": { "type": "single", "position": [1.8, 1, 1] } })"),
                                     "scene.json");
    // 0.2 = 0.4 R: within the DEM's overlap limit of 0.5 R, so a warning (deeper: an error).
    ASSERT_EQ(placed.warnings.size(), 1u);
    EXPECT_EQ(placed.warnings[0],
              "scene.json: datasets[0].groups[1]: 1 of 1 spheres overlap spheres placed before "
              "them (largest overlap 0.2)");

    const Scene crowded = parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "random_fill", "max": [2.0, 1.2, 1.2],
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

// ---- bad input: overlaps, masses, the domain, memory, progress ----

TEST(DemSceneOverlaps, CoincidentExplicitSpheresAreRefusedNamingBoth) {
    EXPECT_EQ(error_of(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "list", "spheres": [
          { "position": [1, 1, 1] }, { "position": [3, 1, 1] }, { "position": [1, 1, 1] } ] } })")),
              "scene.json: datasets[0].groups[0].generator.spheres[2]: coincides with "
              "datasets[0].groups[0].generator.spheres[0] (both at [1, 1, 1]); move it, or set "
              "\"separate\": true in datasets[0].groups[0].generator to push such spheres apart");
}

TEST(DemSceneOverlaps, OverlapsDeeperThanTheDemLimitAreRefused) {
    // Centres 0.4 apart: ξ = 0.6 = 1.2 R, beyond the guard's 0.5 R.
    EXPECT_EQ(error_of(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "single", "position": [1, 1, 1] } },
      { "radius": 0.5, "generator": { "type": "single", "position": [1.4, 1, 1] } })")),
              "scene.json: datasets[0].groups[1].generator: overlaps "
              "datasets[0].groups[0].generator by 1.2 of the smaller radius, more than the limit "
              "of 0.5 (the DEM's overlap guard would stop the first step); move it, or set "
              "\"separate\": true in datasets[0].groups[1].generator to push such spheres apart");
    // A lattice laid over an earlier sphere: the generator's spheres are named by index.
    EXPECT_EQ(error_of(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "single", "position": [0.5, 0.5, 0.5] } },
      { "radius": 0.5, "generator": { "type": "cubic_lattice", "count": 3 } })")),
              "scene.json: datasets[0].groups[1] (sphere 0): coincides with "
              "datasets[0].groups[0].generator (both at [0.5, 0.5, 0.5]); move the generator's "
              "region away from the spheres placed before");
}

TEST(DemSceneOverlaps, SeparatePushesOverlappingSpheresApartUntilTheyTouch) {
    const Scene scene = parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "list", "separate": true, "spheres": [
          { "position": [5, 5, 5] }, { "position": [5, 5, 5] }, { "position": [5.3, 5, 5] } ] } })"),
                                    "scene.json");
    const ObjectGroup& spheres = scene.data_sets.active().group("spheres");
    ASSERT_EQ(spheres.size(), 3u);
    const auto distance = [&](std::size_t i, std::size_t j) {
        const Double3 a = dem::centre(spheres, i);
        const Double3 b = dem::centre(spheres, j);
        return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                         (a[2] - b[2]) * (a[2] - b[2]));
    };
    // The coincident one moved along a random direction of the seed to touching (centres are
    // compensated float pairs: 1e-9 covers their rounding); the third, 0.3 from the first,
    // moved until it is within the limit (ξ <= 0.5 R, a distance >= 0.75) of both.
    EXPECT_NEAR(distance(0, 1), 1.0, 1e-9);
    EXPECT_GE(distance(0, 2), 0.75 - 1e-9);
    EXPECT_GE(distance(1, 2), 0.75 - 1e-9);
}

TEST(DemSceneOverlaps, RandomFillNeverPlacesDeeperThanTheLimit) {
    // max_tries 1 in a crowded box: every sphere still ends within 0.5 R of its neighbours.
    const Scene scene = parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "random_fill", "max": [4, 4, 4], "count": 40,
                                      "max_tries": 1 } })"),
                                    "scene.json");
    const ObjectGroup& spheres = scene.data_sets.active().group("spheres");
    ASSERT_EQ(spheres.size(), 40u);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            const Double3 a = dem::centre(spheres, i);
            const Double3 b = dem::centre(spheres, j);
            const double d =
                std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                          (a[2] - b[2]) * (a[2] - b[2]));
            EXPECT_LE((1.0 - d) / 0.5, 0.5 + 1e-9) << i << ", " << j;
        }
    }
    EXPECT_GT(scene.reports[0].placed_with_overlap, 0u);  // crowded indeed
    // Impossible: the region holds one centre position only.
    EXPECT_EQ(error_of(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "random_fill", "max": [1, 1, 1], "count": 2 } })")),
              "scene.json: datasets[0].groups[0].generator: random_fill: sphere 2 of 2 (radius "
              "0.5) found no position overlapping less than 0.5 of the smaller radius in 10000 "
              "more tries: the region is too crowded (enlarge it or lower count)");
}

TEST(DemSceneMasses, ARadiusWhoseMassAFloatCannotHoldNamesTheGroupAndMaterial) {
    EXPECT_EQ(
        error_of(box_with_group(
            R"({ "radius": 1e-30, "generator": { "type": "single", "position": [1, 1, 1] } })")),
        "scene.json: datasets[0].groups[0].radius: radius 1e-30 with material 'glass' "
        "(density 2500) gives a mass of 1.0472e-86 kg and a moment of inertia of "
        "4.18879e-147 kg·m², outside the range of a 32-bit float (masses are stored and "
        "inertias computed in float); radii from 4.89358e-09 to 9.59291e+06 work with this "
        "material");
    // An explicit sphere's own radius is named the same way.
    EXPECT_THAT(error_of(box_with_group(R"({ "generator": { "type": "list", "spheres": [
          { "position": [1, 1, 1], "radius": 1e-12 } ] } })")),
                HasSubstr("scene.json: datasets[0].groups[0].generator.spheres[0].radius: radius "
                          "1e-12 with material 'glass'"));
}

TEST(DemSceneDomain, ADomainBeyondTheFloatRangeNamesTheCornerAndWhatFits) {
    const auto with_domain = [](const std::string& min, const std::string& max) {
        return R"({ "version": 1, "datasets": [ { "name": "box",
            "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 } ],
            "domain": { "min": )" +
               min + R"(, "max": )" + max + R"( } } ] })";
    };
    EXPECT_EQ(error_of(with_domain("[-1e39, 0, 0]", "[1e39, 1, 1]")),
              "scene.json: datasets[0].domain.min: coordinate -1e+39 does not fit a 32-bit "
              "float, in which the device keeps the domain and the broad-phase grid (coordinates "
              "must lie within ±3.40282e+38)");
    EXPECT_EQ(error_of(with_domain("[-3e38, 0, 0]", "[3e38, 1, 1]")),
              "scene.json: datasets[0].domain.max: the domain's extent 6e+38 along x does not fit "
              "a 32-bit float, in which the broad-phase grid measures it (max − min must be at "
              "most 3.40282e+38)");
}

TEST(DemSceneMemory, ALatticeTooLargeForMemoryIsRefusedBeforeAllocating) {
    // 99 999 999 spheres with an 8 GB limit. The estimate is computed from the attribute layout
    // (scene_memory_test checks it); here the refusal itself, which comes before any vector is
    // sized for the lattice.
    const std::string json = R"({ "version": 1, "datasets": [ { "name": "big",
        "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 } ],
        "domain": { "min": [0, 0, 0], "max": [1000, 1000, 1000] },
        "groups": [ { "radius": 0.5, "generator": { "type": "cubic_lattice",
                                                    "count": 99999999 } } ] } ] })";
    EXPECT_THAT(
        [&] {
            parse_scene(json, "big.json", {.progress = {}, .host_memory_limit = 8'000'000'000});
        },
        testing::ThrowsMessage<InputError>(testing::MatchesRegex(
            "big\\.json: datasets\\[0\\]\\.groups\\[0\\]\\.generator\\.count: 99999999 "
            "spheres need about [0-9.]+ GB of host memory, more than the 8 GB of the "
            "memory limit \\(LoadOptions::host_memory_limit\\) \\(about [0-9]+ bytes per "
            "sphere\\); about [0-9]+ fit in all")));
    // Without a count, the lattice's size is blamed on the spacing that makes it.
    EXPECT_THAT(
        [&] {
            parse_scene(R"({ "version": 1, "datasets": [ { "name": "big",
        "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 } ],
        "domain": { "min": [0, 0, 0], "max": [100, 100, 100] },
        "groups": [ { "radius": 0.5, "generator": { "type": "cubic_lattice", "spacing": 1 } } ] } ] })",
                        "big.json", {.progress = {}, .host_memory_limit = 1'000'000});
        },
        testing::ThrowsMessage<InputError>(testing::StartsWith(
            "big.json: datasets[0].groups[0].generator.spacing: 1000000 spheres need about")));
}

TEST(DemSceneMemory, TheDataSetsLoadedBeforeCount) {
    // Data set "a": 10³ spheres, about 648 kB while loading (kept: 3 × 132 B each, 396 kB, and
    // its walls). Its copy "b" adds one sphere: 1001 × 648 B plus a's 396 kB pass 1 MB.
    const std::string json = R"({ "version": 1, "datasets": [
        { "name": "a", "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 } ],
          "domain": { "min": [0, 0, 0], "max": [10, 11, 10] },
          "groups": [ { "radius": 0.5, "generator": { "type": "cubic_lattice", "count": 1000 } } ] },
        { "name": "b", "base": "a",
          "groups": [ { "radius": 0.5, "generator": { "type": "list",
                                                      "spheres": [ { "position": [5, 10.5, 5] } ] } } ] } ] })";
    EXPECT_THAT(
        [&] { parse_scene(json, "s.json", {.progress = {}, .host_memory_limit = 1'000'000}); },
        testing::ThrowsMessage<InputError>(testing::MatchesRegex(
            "s\\.json: datasets\\[1\\]\\.groups\\[0\\]\\.generator\\.spheres: 1 sphere \\(and "
            "the 1000 placed before\\) \\(with 39[0-9] kB for the data sets before\\) need "
            "about 1\\.0[0-9] MB of host memory, more than the 1 MB of the memory limit .*")));
    // Alone, a fits.
    EXPECT_NO_THROW(parse_scene(json.substr(0, json.find(",\n        { \"name\": \"b\"")) + " ] }",
                                "s.json", {.progress = {}, .host_memory_limit = 1'000'000}));
}

TEST(DemSceneProgress, RandomFillReportsItsProgressEndingAtOne) {
    std::vector<GenerationProgress> calls;
    std::vector<std::string> paths;
    LoadOptions options;
    options.progress = [&](const GenerationProgress& p) {
        calls.push_back(p);
        paths.emplace_back(p.path);
    };
    parse_scene(box_with_group(R"(
      { "radius": 0.5, "generator": { "type": "random_fill", "max": [10, 10, 10], "count": 300 } },
      { "radius": 0.5, "generator": { "type": "single", "position": [5, 15, 5] } })"),
                "scene.json", options);
    // Each group ends with one call at fraction 1 (the fill takes well under the interval, so
    // intermediate calls are not required here; their throttle is ProgressThrottle's).
    ASSERT_GE(calls.size(), 2u);
    EXPECT_EQ(paths.back(), "datasets[0].groups[1]");
    EXPECT_EQ(calls.back().fraction, 1.0);
    EXPECT_EQ(calls.back().placed, 1u);
    const auto fill_end = std::find(paths.begin(), paths.end(), "datasets[0].groups[1]") - 1;
    const GenerationProgress& fill = calls[static_cast<std::size_t>(fill_end - paths.begin())];
    EXPECT_EQ(fill.fraction, 1.0);
    EXPECT_EQ(fill.placed, 300u);
    EXPECT_EQ(fill.requested, 300u);
}

}  // namespace
}  // namespace viper::scene
