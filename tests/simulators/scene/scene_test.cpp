// scene_test.cpp — JSON scenes: building data sets, materials by name, several data sets, the
// run section, the default scene, and the errors for bad input (file, JSON path and reason).
#include "libcompute/simulators/scene/scene.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/scene/generators.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "simulators/scene/scene_errors.hpp"

namespace viper::scene {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::StartsWith;

// A valid one-data-set scene; GROUPS is replaced by the test's group entries.
std::string scene_with_groups(const std::string& groups) {
    std::string text = R"({
  "version": 1,
  "name": "test",
  "datasets": [ {
    "name": "box",
    "parameters": { "dt": 1e-4, "gravity": [0, -9.81, 0] },
    "materials": [
      { "name": "glass", "density": 2500, "stiffness": 1e5, "normal_damping": 5,
        "tangential_damping": 4, "friction": 0.4 },
      { "name": "steel", "density": 7800, "stiffness": 2e5, "friction": 0.5 }
    ],
    "domain": { "min": [0, 0, 0], "max": [10, 20, 10], "walls": true, "wall_material": "steel" },
    "groups": [ GROUPS ]
  } ]
})";
    text.replace(text.find("GROUPS"), 6, groups);
    return text;
}

using test_support::error_of;

void expect_no_overlap(const ObjectGroup& spheres, double tolerance = 1e-9) {
    std::vector<Ball> balls;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        balls.push_back({dem::centre(spheres, i), spheres.attribute("radius").at<float>(i)});
    }
    OverlapGrid grid(0.6);
    for (const Ball& b : balls) {
        ASSERT_LE(grid.max_overlap(b), tolerance);
        grid.insert(b);
    }
}

// ---- building ----

TEST(Scene, BuildsTheDataSetOfAScene) {
    const Scene scene = parse_scene(scene_with_groups(R"({ "material": "glass", "radius": 0.5,
            "generator": { "type": "cubic_lattice", "min": [0, 0, 0], "max": [4, 4, 4],
                           "spacing": 1, "velocity": [1, 2, 3] } })"),
                                    "scene.json");
    EXPECT_EQ(scene.name, "test");
    EXPECT_EQ(scene.source, "scene.json");
    ASSERT_EQ(scene.data_sets.size(), 1u);
    const DataSet& set = scene.data_sets.active();
    EXPECT_EQ(set.name(), "box");
    EXPECT_EQ(set.parameters().as<float>("dt"), 1e-4f);
    EXPECT_EQ(set.parameters().as<Float3>("gravity"), (Float3{0, -9.81f, 0}));
    EXPECT_EQ(set.parameters().as<Float3>("domain_max"), (Float3{10, 20, 10}));
    EXPECT_EQ(set.materials().size(), 2u);
    const dem::Material glass = dem::material(set, 0);
    EXPECT_EQ(glass.density, 2500.f);
    EXPECT_EQ(glass.normal_damping, 5.f);
    EXPECT_EQ(glass.tangential_damping, 4.f);
    EXPECT_EQ(dem::material(set, 1).normal_damping, 0.f);  // defaults

    const ObjectGroup& spheres = set.group("spheres");
    ASSERT_EQ(spheres.size(), 64u);
    EXPECT_EQ(dem::centre(spheres, 0), (dem::Double3{0.5, 0.5, 0.5}));
    EXPECT_EQ(spheres.attribute("velocity").at<Float3>(5), (Float3{1, 2, 3}));
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(0), 0u);
    EXPECT_NEAR(spheres.attribute("mass").at<float>(0), 4.0 / 3.0 * M_PI * 0.125 * 2500, 1e-2);
    const ObjectGroup& walls = set.group("walls");
    ASSERT_EQ(walls.size(), 6u);
    EXPECT_EQ(walls.attribute("material").at<std::uint32_t>(0), 1u);
    EXPECT_EQ(walls.attribute("normal").at<Float3>(3), (Float3{0, -1, 0}));
    EXPECT_EQ(walls.attribute("point").at<Float3>(3), (Float3{10, 20, 10}));

    ASSERT_EQ(scene.reports.size(), 1u);
    EXPECT_EQ(scene.reports[0].type, "cubic_lattice");
    EXPECT_EQ(scene.reports[0].placed, 64u);
    EXPECT_EQ(scene.reports[0].path, "datasets[0].groups[0]");
    EXPECT_THAT(scene.warnings, IsEmpty());
}

TEST(Scene, TheInitialStateIsCapturedForResets) {
    Scene scene = parse_scene(scene_with_groups(R"({ "radius": 0.5, "generator": { "type": "single",
                              "position": [1, 2, 3] } })"),
                              "scene.json");
    DataSet& set = scene.data_sets.active();
    set.group("spheres").attribute("velocity").set(0, Value{Float3{9, 9, 9}});
    scene.data_sets.reset_active();
    EXPECT_EQ(set.group("spheres").attribute("velocity").at<Float3>(0), (Float3{}));
}

TEST(Scene, MaterialsAreResolvedByName) {
    const Scene scene = parse_scene(scene_with_groups(R"(
            { "material": "steel", "radius": 0.5,
              "generator": { "type": "single", "position": [1, 1, 1] } },
            { "radius": 0.5, "generator": { "type": "list", "spheres": [
                { "position": [3, 1, 1] }, { "position": [5, 1, 1], "material": "steel" } ] } })"),
                                    "scene.json");
    const ObjectGroup& spheres = scene.data_sets.active().group("spheres");
    ASSERT_EQ(spheres.size(), 3u);
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(0), 1u);
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(1), 0u);  // default: the first
    EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(2), 1u);
    EXPECT_EQ(scene.material_index("box", "steel"), 1u);
    EXPECT_THAT(scene.material_names.at("box"), ElementsAre("glass", "steel"));
    EXPECT_THAT([&] { scene.material_index("box", "gold"); },
                testing::ThrowsMessage<Error>(HasSubstr("known materials: glass, steel")));
}

TEST(Scene, SingleSpheresTakeTheirOwnValues) {
    const Scene scene =
        parse_scene(scene_with_groups(R"({ "name": "probe", "generator": { "type": "single",
            "position": [1.25, 2.5, 3.75], "radius": 0.3, "velocity": [0, -2, 0],
            "angular_velocity": [0, 0, 7], "orientation": [0, 0, 2, 0] } })"),
                    "scene.json");
    const ObjectGroup& probe = scene.data_sets.active().group("probe");
    ASSERT_EQ(probe.size(), 1u);
    EXPECT_EQ(dem::centre(probe, 0), (dem::Double3{1.25, 2.5, 3.75}));
    EXPECT_EQ(probe.attribute("radius").at<float>(0), 0.3f);
    EXPECT_EQ(probe.attribute("velocity").at<Float3>(0), (Float3{0, -2, 0}));
    EXPECT_EQ(probe.attribute("angular_velocity").at<Float3>(0), (Float3{0, 0, 7}));
    EXPECT_EQ(probe.attribute("orientation").at<Quaternion>(0), (Quaternion{0, 0, 1, 0}));
    EXPECT_EQ(scene.data_sets.active().group("spheres").size(), 0u);  // always there, empty
}

TEST(Scene, PolydisperseRandomFillIsDeterministicAndOverlapFree) {
    const std::string json = scene_with_groups(R"({ "radius": { "min": 0.4, "max": 0.6 },
        "generator": { "type": "random_fill", "count": 500, "seed": 7, "velocity_jitter": 0.5 } })");
    const Scene a = parse_scene(json, "scene.json");
    const Scene b = parse_scene(json, "scene.json");
    const ObjectGroup& spheres = a.data_sets.active().group("spheres");
    ASSERT_EQ(spheres.size(), 500u);
    expect_no_overlap(spheres, 0);
    for (const char* name : {"position", "position_low", "radius", "velocity"}) {
        const Attribute& x = spheres.attribute(name);
        const Attribute& y = b.data_sets.active().group("spheres").attribute(name);
        ASSERT_EQ(x.byte_size(), y.byte_size());
        EXPECT_EQ(std::memcmp(x.bytes(), y.bytes(), x.byte_size()), 0) << name;
    }
    float lowest = 1, highest = 0;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const float r = spheres.attribute("radius").at<float>(i);
        lowest = std::min(lowest, r);
        highest = std::max(highest, r);
        const Float3 v = spheres.attribute("velocity").at<Float3>(i);
        EXPECT_LE(std::abs(v.x), 0.5f);
        const auto c = dem::centre(spheres, i);
        EXPECT_GE(c[1] - r, 0.0);  // default region: the domain
        EXPECT_LE(c[1] + r, 20.0);
    }
    EXPECT_GE(lowest, 0.4f);
    EXPECT_LE(highest, 0.6f);
    EXPECT_LT(highest - lowest, 0.2f + 1e-6f);
    EXPECT_GT(highest - lowest, 0.15f);
    EXPECT_EQ(a.reports[0].placed_with_overlap, 0u);
    EXPECT_GE(a.reports[0].tries, 500u);
}

TEST(Scene, HexagonalClosePackingTouchesAtTwiceTheRadius) {
    const Scene scene = parse_scene(scene_with_groups(R"({ "radius": 0.5, "generator": {
            "type": "hexagonal_close_packing", "min": [0, 0, 0], "max": [5, 5, 5] } })"),
                                    "scene.json");
    const ObjectGroup& spheres = scene.data_sets.active().group("spheres");
    ASSERT_GT(spheres.size(), 50u);
    expect_no_overlap(spheres);
    const auto first = dem::centre(spheres, 0);
    double nearest = 1e9;
    for (std::size_t i = 1; i < spheres.size(); ++i) {
        const auto c = dem::centre(spheres, i);
        nearest = std::min(nearest, std::hypot(c[0] - first[0], c[1] - first[1], c[2] - first[2]));
    }
    EXPECT_NEAR(nearest, 1.0, 1e-6);
}

TEST(Scene, LatticeCountAndJitterKeepSpheresApart) {
    const Scene scene =
        parse_scene(scene_with_groups(R"({ "radius": 0.5, "generator": { "type": "cubic_lattice",
            "spacing": 1.2, "count": 300, "position_jitter": 0.1, "seed": 3 } })"),
                    "scene.json");
    const ObjectGroup& spheres = scene.data_sets.active().group("spheres");
    EXPECT_EQ(spheres.size(), 300u);
    expect_no_overlap(spheres, 0);
    EXPECT_NE(dem::centre(spheres, 0)[0], 0.6);  // jittered
}

TEST(Scene, LaterGeneratorsReportOverlapsWithEarlierSpheres) {
    const Scene scene = parse_scene(scene_with_groups(R"(
            { "radius": 0.5, "generator": { "type": "single", "position": [5, 5, 5] } },
            { "radius": 0.5, "generator": { "type": "single", "position": [5.8, 5, 5] } })"),
                                    "scene.json");
    // An overlap of 0.2 = 0.4 R, within the DEM's limit of 0.5 R (deeper ones are refused).
    ASSERT_EQ(scene.reports.size(), 2u);
    EXPECT_EQ(scene.reports[1].placed_with_overlap, 1u);
    EXPECT_NEAR(scene.reports[1].max_overlap, 0.2, 1e-9);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_THAT(scene.warnings[0],
                AllOf(StartsWith("scene.json: datasets[0].groups[1]: 1 of 1 spheres overlap")));
}

TEST(Scene, RandomFillAvoidsSpheresOfEarlierGroups) {
    const Scene scene = parse_scene(scene_with_groups(R"(
            { "name": "big", "radius": 0.5, "generator": { "type": "cubic_lattice",
              "max": [10, 4, 10], "spacing": 2 } },
            { "radius": 0.3, "generator": { "type": "random_fill", "max": [10, 4, 10],
              "count": 300 } })"),
                                    "scene.json");
    const DataSet& set = scene.data_sets.active();
    std::vector<Ball> balls;
    for (const char* name : {"big", "spheres"}) {
        const ObjectGroup& g = set.group(name);
        for (std::size_t i = 0; i < g.size(); ++i) {
            balls.push_back({dem::centre(g, i), g.attribute("radius").at<float>(i)});
        }
    }
    EXPECT_EQ(balls.size(), set.group("big").size() + 300);
    OverlapGrid grid(0.5);
    for (const Ball& b : balls) {
        EXPECT_LE(grid.max_overlap(b), 0.0);
        grid.insert(b);
    }
}

TEST(Scene, WallSidesAndPlanes) {
    const Scene scene = parse_scene(R"({ "version": 1, "datasets": [ { "name": "open",
        "materials": [ { "name": "m", "density": 1000, "stiffness": 1e5 } ],
        "domain": { "min": [0, 0, 0], "max": [1, 2, 3], "walls": ["-y", "+x"] },
        "planes": [ { "point": [0, 0.5, 0], "normal": [0, 2, 0] } ] } ] })",
                                    "walls.json");
    const ObjectGroup& walls = scene.data_sets.active().group("walls");
    ASSERT_EQ(walls.size(), 3u);
    EXPECT_EQ(walls.attribute("normal").at<Float3>(0), (Float3{-1, 0, 0}));  // +x wall
    EXPECT_EQ(walls.attribute("point").at<Float3>(0), (Float3{1, 2, 3}));
    EXPECT_EQ(walls.attribute("normal").at<Float3>(1), (Float3{0, 1, 0}));  // -y wall (floor)
    EXPECT_EQ(walls.attribute("normal").at<Float3>(2), (Float3{0, 1, 0}));  // the plane, unit
    EXPECT_EQ(scene.name, "walls");                                         // from the source name
}

TEST(Scene, SeveralDataSetsWithABaseAndAnActiveOne) {
    const Scene scene = parse_scene(R"({ "version": 1, "active": "wet", "datasets": [
        { "name": "dry", "parameters": { "dt": 2e-4 },
          "materials": [ { "name": "sand", "density": 2600, "stiffness": 1e5, "friction": 0.3 } ],
          "domain": { "min": [0, 0, 0], "max": [5, 5, 5] },
          "groups": [ { "radius": 0.25, "generator": { "type": "cubic_lattice", "count": 10 } } ] },
        { "name": "wet", "base": "dry", "parameters": { "dt": 1e-4 },
          "materials": [ { "name": "sand", "friction": 0.8 },
                         { "name": "glue", "density": 1200, "stiffness": 1e4 } ],
          "groups": [ { "radius": 0.25, "material": "glue",
                        "generator": { "type": "single", "position": [4, 4, 4] } } ] },
        { "name": "other", "materials": [ { "name": "x", "density": 1, "stiffness": 1 } ] }
      ] })",
                                    "sets.json");
    ASSERT_EQ(scene.data_sets.size(), 3u);
    EXPECT_EQ(scene.data_sets.active().name(), "wet");
    const DataSet& dry = scene.data_sets.get("dry");
    const DataSet& wet = scene.data_sets.get("wet");
    EXPECT_EQ(dry.parameters().as<float>("dt"), 2e-4f);
    EXPECT_EQ(wet.parameters().as<float>("dt"), 1e-4f);
    EXPECT_EQ(dem::material(dry, 0).friction, 0.3f);
    EXPECT_EQ(dem::material(wet, 0).friction, 0.8f);
    EXPECT_EQ(dem::material(wet, 0).density, 2600.f);  // inherited
    EXPECT_EQ(wet.materials().size(), 2u);
    EXPECT_EQ(dry.group("spheres").size(), 10u);
    EXPECT_EQ(wet.group("spheres").size(), 11u);
    EXPECT_EQ(wet.group("walls").size(), 6u);
    EXPECT_EQ(wet.group("spheres").attribute("material").at<std::uint32_t>(10), 1u);
    EXPECT_THAT(scene.material_names.at("wet"), ElementsAre("sand", "glue"));
    EXPECT_EQ(scene.data_sets.get("other").group("spheres").size(), 0u);
}

TEST(Scene, RunSettings) {
    std::string json = scene_with_groups("");
    json.replace(json.rfind('}'), 1,
                 R"(, "run": { "steps": 1000, "output": { "format": "lammps", "every": 10,
                    "directory": "out" }, "checkpoint": { "every": 500, "path": "c.ckp" } } })");
    const Scene scene = parse_scene(json, "scene.json");
    ASSERT_TRUE(scene.run.steps.has_value());
    EXPECT_EQ(*scene.run.steps, 1000u);
    ASSERT_TRUE(scene.run.output.has_value());
    EXPECT_EQ(scene.run.output->format, "lammps");
    EXPECT_EQ(scene.run.output->every, 10u);
    EXPECT_EQ(scene.run.output->directory, "out");
    ASSERT_TRUE(scene.run.checkpoint.has_value());
    EXPECT_EQ(scene.run.checkpoint->path, "c.ckp");
}

TEST(Scene, RunBroadphaseChoosesTheMethodAndOverridesItsRebuildPolicy) {
    std::string json = scene_with_groups("");
    json.replace(json.rfind('}'), 1,
                 R"(, "run": { "broadphase": { "method": "compound", "rebuild": "fixed_skip",
                    "offset": 0.3, "max_speed": 2.5 } } })");
    const Scene scene = parse_scene(json, "scene.json");
    EXPECT_EQ(scene.run.broadphase.method, "compound");
    const auto policy =
        with_overrides(default_rebuild_policy("compound"), scene.run.broadphase.rebuild);
    EXPECT_EQ(policy.rule, RebuildRule::fixed_skip);
    EXPECT_EQ(policy.offset_fraction, 0.3f);
    EXPECT_EQ(policy.max_speed, 2.5f);
    // Nothing given: nothing overridden.
    const Scene plain = parse_scene(scene_with_groups(""), "scene.json");
    EXPECT_FALSE(plain.run.broadphase.method.has_value());
    EXPECT_FALSE(plain.run.broadphase.rebuild.rule.has_value());
}

TEST(Scene, WarnsWhenTheTimeStepIsTooLargeForTheContacts) {
    std::string json = scene_with_groups(
        R"({ "radius": 0.5, "generator": { "type": "single", "position": [1, 1, 1] } })");
    json.replace(json.find("1e-4"), 4, "0.1");
    const Scene scene = parse_scene(json, "scene.json");
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_THAT(scene.warnings[0],
                AllOf(StartsWith("scene.json: datasets[0] ('box'): dt = 0.1 s is above t_c/20"),
                      HasSubstr("for glass–glass contacts (contact time t_c = 0.254158 s for the "
                                "lightest sphere, m = 1309 kg)")));
}

TEST(Scene, CommentsAreAllowed) {
    const Scene scene = parse_scene(R"({
        // a comment
        "version": 1, /* another */ "datasets": [ { "name": "a" } ] })",
                                    "c.json");
    EXPECT_EQ(scene.data_sets.size(), 1u);
}

TEST(Scene, LoadsFromAFile) {
    const auto path = std::filesystem::temp_directory_path() / "viper_scene_test_load.json";
    {
        std::ofstream file(path);
        file << scene_with_groups(
            R"({ "radius": 0.5, "generator": { "type": "single", "position": [1, 1, 1] } })");
    }
    const Scene scene = load_scene(path);
    EXPECT_EQ(scene.source, path.string());
    EXPECT_EQ(scene.data_sets.active().group("spheres").size(), 1u);
    std::filesystem::remove(path);
    EXPECT_THAT(
        [&] { load_scene(path); },
        testing::ThrowsMessage<Error>(AllOf(HasSubstr(path.string()), HasSubstr("no such file"))));
}

// ---- the default scene ----

TEST(DefaultScene, PoursTheStatedNumberOfSpheresIntoABox) {
    const Scene scene = load_default_scene();
    EXPECT_EQ(scene.name, "pour");
    const DataSet& set = scene.data_sets.active();
    EXPECT_EQ(set.name(), "pour");
    const ObjectGroup& spheres = set.group("spheres");
    ASSERT_EQ(spheres.size(), kDefaultSceneSpheres);
    EXPECT_EQ(set.group("walls").size(), 6u);
    ASSERT_EQ(scene.reports.size(), 1u);
    EXPECT_EQ(scene.reports[0].placed, kDefaultSceneSpheres);
    EXPECT_EQ(scene.reports[0].placed_with_overlap, 0u);
    EXPECT_THAT(scene.warnings, IsEmpty());  // in particular dt <= t_c/20
    const Float3 lo = set.parameters().as<Float3>("domain_min");
    const Float3 hi = set.parameters().as<Float3>("domain_max");
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const auto c = dem::centre(spheres, i);
        const double r = spheres.attribute("radius").at<float>(i);
        ASSERT_GE(r, 0.475 - 1e-6);
        ASSERT_LE(r, 0.525 + 1e-6);
        ASSERT_GE(c[0] - r, lo.x);
        ASSERT_LE(c[1] + r, hi.y);
    }
    // The frictionless twin for comparison.
    ASSERT_EQ(scene.data_sets.size(), 2u);
    const DataSet& twin = scene.data_sets.get("pour_frictionless");
    EXPECT_EQ(twin.group("spheres").size(), kDefaultSceneSpheres);
    EXPECT_EQ(dem::material(twin, 0).friction, 0.f);
    EXPECT_EQ(dem::material(set, 0).friction, 0.4f);
    ASSERT_TRUE(scene.run.output.has_value());
    const std::string text = summary(scene);
    EXPECT_THAT(text, HasSubstr("data set 'pour' (active): dt = 0.0001 s, 25000 spheres, 6 walls; "
                                "materials: glass, steel\n"));
    EXPECT_THAT(text, HasSubstr("datasets[0].groups[0] (pour/spheres): random_fill placed 25000 "
                                "of 25000 in "));
}

// ---- errors: file, JSON path and reason ----

struct BadScene {
    const char* what;
    std::string json;
    std::string message;  // the whole message, or its start when it ends in "…"
};

std::vector<BadScene> bad_scenes() {
    const auto group = [](const std::string& g) { return scene_with_groups(g); };
    return {
        {"negative radius",
         group(R"({ "radius": 0.5, "generator": { "type": "single", "position": [1,1,1] } },
                  { "radius": -0.5, "generator": { "type": "single", "position": [1,1,1] } })"),
         "scene.json: datasets[0].groups[1].radius: must be > 0 (got -0.5)"},
        {"unknown key", group(R"({ "radius": 0.5, "colour": "red", "generator": { "type": "single",
                  "position": [1,1,1] } })"),
         "scene.json: datasets[0].groups[0]: unknown key 'colour' (valid keys for a group: "
         "generator, material, name, radius)"},
        {"unknown generator key",
         group(R"({ "radius": 0.5, "generator": { "type": "random_fill", "count": 3,
                  "spacing": 1 } })"),
         "scene.json: datasets[0].groups[0].generator: unknown key 'spacing' (valid keys for "
         "random_fill: angular_velocity, count, max, max_tries, min, seed, type, velocity, "
         "velocity_jitter)"},
        {"unknown material",
         group(R"({ "material": "gold", "radius": 0.5, "generator": { "type": "single",
                  "position": [1,1,1] } })"),
         "scene.json: datasets[0].groups[0].material: unknown material 'gold' (known "
         "materials: glass, steel)"},
        {"wrong type",
         group(R"({ "radius": "big", "generator": { "type": "single", "position": [1,1,1] } })"),
         "scene.json: datasets[0].groups[0].radius: expected a number or {\"min\": r0, \"max\": "
         "r1}, got \"big\""},
        {"short vector",
         group(R"({ "radius": 0.5, "generator": { "type": "single", "position": [1,1] } })"),
         "scene.json: datasets[0].groups[0].generator.position: expected an array of 3 numbers "
         "[x, y, z], got an array of 2 elements"},
        {"missing key", group(R"({ "radius": 0.5, "generator": { "type": "random_fill" } })"),
         "scene.json: datasets[0].groups[0].generator: missing required key 'count'"},
        {"unknown generator", group(R"({ "radius": 0.5, "generator": { "type": "poisson" } })"),
         "scene.json: datasets[0].groups[0].generator.type: unknown generator type 'poisson' "
         "(valid: cubic_lattice, hexagonal_close_packing, random_fill, single, list, from_file)"},
        {"spacing too small",
         group(R"({ "radius": 0.5, "generator": { "type": "cubic_lattice", "spacing": 0.9 } })"),
         "scene.json: datasets[0].groups[0].generator.spacing: must be >= 1 (2 × the largest "
         "radius) so that spheres do not overlap (got 0.9)"},
        {"region outside the domain",
         group(R"({ "radius": 0.5, "generator": { "type": "random_fill", "count": 1,
                  "max": [10, 30, 10] } })"),
         "scene.json: datasets[0].groups[0].generator: the region [0, 0, 0] – [10, 30, 10] "
         "extends outside the domain [0, 0, 0] – [10, 20, 10]"},
        {"lattice too small for count",
         group(R"({ "radius": 0.5, "generator": { "type": "cubic_lattice",
                  "max": [2, 2, 2], "count": 9 } })"),
         "scene.json: datasets[0].groups[0].generator.count: the lattice in the region [0, 0, 0] "
         "– [2, 2, 2] holds only 8 spheres, fewer than 9"},
        {"region too small",
         group(R"({ "radius": 0.5, "generator": { "type": "random_fill", "count": 1,
                  "max": [0.5, 1, 1] } })"),
         "scene.json: datasets[0].groups[0].generator: random_fill: the region [0, 0, 0] – "
         "[0.5, 1, 1] is too small for a sphere of radius 0.5"},
        {"negative count",
         group(R"({ "radius": 0.5, "generator": { "type": "random_fill", "count": -3 } })"),
         "scene.json: datasets[0].groups[0].generator.count: must be >= 0 (got -3)"},
        {"fractional count",
         group(R"({ "radius": 0.5, "generator": { "type": "random_fill", "count": 2.5 } })"),
         "scene.json: datasets[0].groups[0].generator.count: expected a non-negative integer, "
         "got 2.5"},
        {"radius range reversed",
         group(R"({ "radius": { "min": 0.6, "max": 0.4 }, "generator": { "type": "single",
                  "position": [1,1,1] } })"),
         "scene.json: datasets[0].groups[0].radius.max: must be >= min (0.6), got 0.4"},
        {"sphere outside the domain",
         group(R"({ "radius": 0.5, "generator": { "type": "single", "position": [1, 25, 1] } })"),
         "scene.json: datasets[0].groups[0].generator.position: lies outside the domain "
         "[0, 0, 0] – [10, 20, 10]"},
        {"list entry", group(R"({ "radius": 0.5, "generator": { "type": "list", "spheres": [
                  { "position": [1,1,1] }, { "position": [2,2,2], "speed": 1 } ] } })"),
         "scene.json: datasets[0].groups[0].generator.spheres[1]: unknown key 'speed' (valid "
         "keys for a sphere: angular_velocity, material, orientation, position, radius, "
         "velocity)"},
        {"group named like the walls",
         group(R"({ "name": "walls", "radius": 0.5, "generator": { "type": "single",
                  "position": [1,1,1] } })"),
         "scene.json: datasets[0].groups[0].name: group 'walls' holds planes, not spheres; "
         "choose another name"},
        {"newer version", R"({ "version": 2, "datasets": [] })",
         "scene.json: version: version 2 is newer than this viper supports (1)"},
        {"no data sets", R"({ "version": 1, "datasets": [] })",
         "scene.json: datasets: needs at least one data set"},
        {"not an object", R"([1, 2])",
         "scene.json: a scene is a JSON object {\"version\": 1, \"datasets\": [...]}, got an "
         "array"},
        {"missing version", R"({ "datasets": [] })", "scene.json: missing required key 'version'"},
        {"duplicate data set",
         R"({ "version": 1, "datasets": [ { "name": "a" }, { "name": "a" } ] })",
         "scene.json: datasets[1].name: duplicate data set name 'a' (also datasets[0])"},
        {"unknown base", R"({ "version": 1, "datasets": [ { "name": "a", "base": "b" } ] })",
         "scene.json: datasets[0].base: unknown data set 'b' (a base must be defined earlier in "
         "the file; earlier data sets: none)"},
        {"unknown active", R"({ "version": 1, "active": "z", "datasets": [ { "name": "a" } ] })",
         "scene.json: active: unknown data set 'z' (data sets: a)"},
        {"material missing stiffness",
         R"({ "version": 1, "datasets": [ { "name": "a", "materials": [
               { "name": "m", "density": 1 } ] } ] })",
         "scene.json: datasets[0].materials[0]: missing required key 'stiffness'"},
        {"negative friction",
         R"({ "version": 1, "datasets": [ { "name": "a", "materials": [
               { "name": "m", "density": 1, "stiffness": 1, "friction": -1 } ] } ] })",
         "scene.json: datasets[0].materials[0].friction: must be >= 0 (got -1)"},
        {"duplicate material",
         R"({ "version": 1, "datasets": [ { "name": "a", "materials": [
               { "name": "m", "density": 1, "stiffness": 1 },
               { "name": "m", "density": 2, "stiffness": 1 } ] } ] })",
         "scene.json: datasets[0].materials[1].name: duplicate material name 'm' (also "
         "datasets[0].materials[0])"},
        {"no materials for the walls",
         R"({ "version": 1, "datasets": [ { "name": "a",
               "domain": { "min": [0,0,0], "max": [1,1,1] } } ] })",
         "scene.json: datasets[0].domain: needs a material, but data set 'a' defines none (add "
         "them under datasets[0].materials)"},
        {"domain min above max",
         R"({ "version": 1, "datasets": [ { "name": "a",
               "domain": { "min": [0,2,0], "max": [1,1,1] } } ] })",
         "scene.json: datasets[0].domain.max: must be greater than min in every component (min "
         "[0, 2, 0], max [1, 1, 1])"},
        {"zero plane normal",
         R"({ "version": 1, "datasets": [ { "name": "a",
               "materials": [ { "name": "m", "density": 1, "stiffness": 1 } ],
               "planes": [ { "point": [0,0,0], "normal": [0,0,0] } ] } ] })",
         "scene.json: datasets[0].planes[0].normal: must not be zero"},
        {"bad wall side",
         R"({ "version": 1, "datasets": [ { "name": "a",
               "materials": [ { "name": "m", "density": 1, "stiffness": 1 } ],
               "domain": { "min": [0,0,0], "max": [1,1,1], "walls": ["-y", "top"] } } ] })",
         "scene.json: datasets[0].domain.walls[1]: unknown wall 'top' (valid: -x, +x, -y, +y, "
         "-z, +z)"},
        {"zero dt",
         R"({ "version": 1, "datasets": [ { "name": "a", "parameters": { "dt": 0 } } ] })",
         "scene.json: datasets[0].parameters.dt: must be > 0 (got 0)"},
        {"unknown parameter",
         R"({ "version": 1, "datasets": [ { "name": "a", "parameters": { "gravty": [0,0,0] } } ] })",
         "scene.json: datasets[0].parameters: unknown key 'gravty' (valid keys for parameters: "
         "dt, external_force, gravity)"},
        {"unknown output format",
         R"({ "version": 1, "datasets": [ { "name": "a" } ],
              "run": { "output": { "format": "pdb" } } })",
         "scene.json: run.output.format: unknown output format 'pdb' (valid: vtp, lammps, xyz, "
         "csv; also vtk, dump, extxyz)"},
        {"unknown broad phase",
         R"({ "version": 1, "datasets": [ { "name": "a" } ],
              "run": { "broadphase": { "method": "octree" } } })",
         "scene.json: run.broadphase.method: unknown method 'octree' (known: binning, …"},
        {"fixed skip without a speed limit",
         R"({ "version": 1, "datasets": [ { "name": "a" } ],
              "run": { "broadphase": { "rebuild": "fixed_skip" } } })",
         "scene.json: run.broadphase: rebuild 'fixed_skip' needs 'max_speed'…"},
        {"unknown rebuild rule",
         R"({ "version": 1, "datasets": [ { "name": "a" } ],
              "run": { "broadphase": { "rebuild": "never" } } })",
         "scene.json: run.broadphase.rebuild: unknown rebuild rule 'never'…"},
        {"no region without a domain",
         R"({ "version": 1, "datasets": [ { "name": "a",
               "materials": [ { "name": "m", "density": 1, "stiffness": 1 } ],
               "groups": [ { "radius": 1, "generator": { "type": "random_fill", "count": 1 } } ]
             } ] })",
         "scene.json: datasets[0].groups[0].generator: missing required key 'min' (the data set "
         "has no domain to default to)"},
        {"duplicate key", R"({ "version": 1, "datasets": [ { "name": "a", "name": "b" } ] })",
         "scene.json: datasets[0]: duplicate key 'name'"},
        {"duplicate top-level key", R"({ "version": 1, "version": 1, "datasets": [] })",
         "scene.json: duplicate key 'version'"},
        {"syntax error", "{\n  \"version\": 1,\n  \"datasets\": [ { \"name\": \"a\", } ]\n}",
         "scene.json:3:32: JSON syntax error: …"},
        {"unterminated", "{ \"version\": 1,\n\"datasets\": [",
         "scene.json:2:14: JSON syntax error: …"},
    };
}

TEST(SceneErrors, NameTheFileThePathAndTheReason) {
    for (const BadScene& bad : bad_scenes()) {
        const std::string message = error_of(bad.json);
        const std::string ellipsis = "…";
        if (bad.message.size() >= ellipsis.size() &&
            bad.message.compare(bad.message.size() - ellipsis.size(), ellipsis.size(), ellipsis) ==
                0) {
            EXPECT_THAT(message,
                        StartsWith(bad.message.substr(0, bad.message.size() - ellipsis.size())))
                << bad.what;
        } else {
            EXPECT_EQ(message, bad.message) << bad.what;
        }
    }
}

TEST(SceneErrors, SyntaxErrorsExplainWhatWasExpected) {
    const std::string message =
        error_of("{\n  \"version\": 1,\n  \"datasets\": [ { \"name\": \"a\", } ]\n}");
    EXPECT_THAT(message, HasSubstr("expected string literal"));
    EXPECT_THAT(message, testing::Not(HasSubstr("json.exception")));
}

TEST(SceneErrors, NumbersBeyondADoubleAreRefusedAtTheirPath) {
    EXPECT_EQ(error_of(R"({"version": 1e400})"),
              "scene.json:1:13: version: number 1e400 is beyond the range of a double (about "
              "±1.8e308)");
    EXPECT_EQ(error_of(scene_with_groups(R"(
            { "radius": 0.5, "generator": { "type": "random_fill", "count": 1e309 } })")),
              "scene.json:14:77: datasets[0].groups[0].generator.count: number 1e309 is beyond "
              "the range of a double (about ±1.8e308)");
    EXPECT_THAT(error_of(R"({"version": 1, "datasets": [{"name": "a",
                  "parameters": {"dt": -1e400}}]})"),
                HasSubstr("scene.json:2:40: datasets[0].parameters.dt: number -1e400 is beyond"));
}

TEST(SceneErrors, FilesThatCannotBeReadAreNamed) {
    const auto directory = std::filesystem::temp_directory_path();
    EXPECT_THAT([&] { load_scene(directory); },
                testing::ThrowsMessage<InputError>("cannot read scene file '" + directory.string() +
                                                   "': it is a directory"));
    EXPECT_THAT([&] { load_scene(directory / "viper_no_such_scene.json"); },
                testing::ThrowsMessage<InputError>(HasSubstr("no such file")));
}

TEST(TextPosition, CountsLinesAndColumnsFromOne) {
    const auto at = [](std::size_t offset) {
        const TextPosition p = text_position("ab\ncd", offset);
        return std::to_string(p.line) + ":" + std::to_string(p.column);
    };
    EXPECT_EQ(at(0), "1:1");
    EXPECT_EQ(at(1), "1:2");
    EXPECT_EQ(at(3), "2:1");
    EXPECT_EQ(at(4), "2:2");
}

}  // namespace
}  // namespace viper::scene
