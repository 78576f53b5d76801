// Specification: the LabSphere generator builds a seeded, always solvable labyrinth of wedges
// between two spheres and writes it as a normal scene file; the device runs it as the CPU
// reference does; and gravity turned along the maze's passages steers every sphere into a sink.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "labsphere_fixtures.hpp"
#include "libcompute/runtime/simulator/command.hpp"
#include "libcompute/simulators/labsphere/labsphere.hpp"
#include "libcompute/simulators/labsphere/labsphere_scene.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::labsphere {
namespace {

DataSets maze_data_sets(const Maze& maze) {
    DataSets sets;
    dem::StepParameters parameters;
    parameters.dt = maze.settings.dt;
    const auto g = maze.cell_direction(maze.start);
    parameters.gravity = {g[0] * maze.settings.gravity, g[1] * maze.settings.gravity,
                          g[2] * maze.settings.gravity};
    auto& set = dem::make_dem_data_set(sets.add("labsphere"), parameters);
    dem::add_material(set, maze.settings.material);
    add_maze(set, maze);
    return sets;
}

TEST(LabSphereMaze, EveryCellIsReachableFromTheStart) {
    // A spanning tree: all cells reachable, cells − 1 passages (each listed from both ends).
    for (const std::uint64_t seed : {1u, 2u, 3u, 42u}) {
        for (const auto& [bands, sectors] : {std::pair{2u, 8u}, std::pair{4u, 12u}}) {
            MazeSettings settings;
            settings.seed = seed;
            settings.bands = bands;
            settings.sectors = sectors;
            const Maze maze = generate_maze(settings);
            ASSERT_EQ(maze.reachable_from(maze.start), maze.cell_count()) << "seed " << seed;
            std::size_t passages = 0;
            for (const auto& list : maze.open)
                passages += list.size();
            EXPECT_EQ(passages, 2 * (maze.cell_count() - 1));
            // Walls: every side between neighbours that is not a passage, plus both caps.
            const std::size_t sides = bands * sectors + (bands - 1) * sectors;
            EXPECT_EQ(maze.walls.size(), sides - (maze.cell_count() - 1) + 2 * sectors);
            for (const auto sink : maze.sink_cells)
                EXPECT_FALSE(maze.path(maze.start, sink).empty());
        }
    }
}

TEST(LabSphereMaze, SameSeedSameMazeOtherSeedOtherMaze) {
    MazeSettings settings;
    settings.bands = 4;
    settings.sectors = 12;
    settings.seed = 5;
    const auto a = scene_json(generate_maze(settings));
    EXPECT_EQ(a, scene_json(generate_maze(settings)));
    settings.seed = 6;
    EXPECT_NE(a, scene_json(generate_maze(settings)));
}

TEST(LabSphereMaze, WallsReachBeyondTheOuterSphere) {
    // Thesis fig. 27: one triangle edge lies entirely outside the outer boundary sphere, so
    // the wedge (triangle ∩ sphere) closes its side of the cell completely.
    const Maze maze = generate_maze({});
    for (const Wedge& w : maze.walls) {
        const Eigen::Vector3d b(w.b[0], w.b[1], w.b[2]), c(w.c[0], w.c[1], w.c[2]);
        const double t = std::clamp(-b.dot(c - b) / (c - b).squaredNorm(), 0.0, 1.0);
        EXPECT_GT((b + t * (c - b)).norm(), maze.settings.outer_radius);
        EXPECT_EQ(w.a, (Double3{0, 0, 0}));
    }
}

TEST(LabSphereMaze, CellOfFindsTheCellOfItsOwnCentre) {
    const Maze maze = generate_maze({.bands = 4, .sectors = 12});
    for (std::size_t cell = 0; cell < maze.cell_count(); ++cell)
        EXPECT_EQ(maze.cell_of(maze.resting_point(cell)), cell);
}

TEST(LabSphereMaze, BadSettingsAreRefused) {
    EXPECT_THROW(generate_maze({.sectors = 2}), Error);
    EXPECT_THROW(generate_maze({.inner_radius = 3, .outer_radius = 3.2}), Error);
    EXPECT_THROW(generate_maze({.sink_radius = 0.3}), Error);  // < 2 sphere radii
}

TEST(LabSphereScene, TheSceneFileLoadsIntoTheSameDataSet) {
    const Maze maze = generate_maze({.seed = 3});
    const auto scene = scene::parse_scene(scene_json(maze), "labsphere.json");
    EXPECT_EQ(scene.run.program, std::optional<std::string>("thesis"));
    const auto& loaded = scene.data_sets.active();
    auto built_sets = maze_data_sets(maze);
    const auto& built = built_sets.active();
    ASSERT_EQ(wedge_count(loaded), maze.walls.size());
    ASSERT_EQ(sink_count(loaded), maze.sink_cells.size());
    ASSERT_EQ(loaded.group(dem::kSpheres).size(), maze.settings.players);
    EXPECT_TRUE(has_double_sphere_boundary(loaded));
    EXPECT_EQ(double_sphere_boundary(loaded).outer_radius, maze.settings.outer_radius);
    for (const char* name : {"corner_a", "corner_b", "corner_c", "normal"}) {
        const auto& a = loaded.group(kWedges).attribute(name);
        const auto& b = built.group(kWedges).attribute(name);
        EXPECT_EQ(0, std::memcmp(a.bytes(), b.bytes(), a.byte_size())) << name;
    }
    for (std::size_t i = 0; i < maze.settings.players; ++i)
        EXPECT_EQ(dem::centre(loaded.group(dem::kSpheres), i),
                  dem::centre(built.group(dem::kSpheres), i));
}

// docs/examples/labsphere.json is the generator's output for seed 7 with the defaults, so the
// example `viper run docs/examples/labsphere.json` runs the tested maze. Regenerate it with
// VIPER_WRITE_LABSPHERE_EXAMPLE=1 when the generator changes on purpose.
TEST(LabSphereScene, TheExampleSceneIsTheGeneratorsOutput) {
    const auto path =
        std::filesystem::path(__FILE__).parent_path() / "../../../docs/examples" / "labsphere.json";
    const std::string generated = scene_json(generate_maze({.seed = 7})) + "\n";
    if (std::getenv("VIPER_WRITE_LABSPHERE_EXAMPLE"))
        std::ofstream(path) << generated;
    // Compared as data, not text: libm may round sin/cos differently in the last bit.
    const auto stored = scene::load_scene(path);
    const auto fresh = scene::parse_scene(generated, "generated");
    const auto& a = stored.data_sets.active();
    const auto& b = fresh.data_sets.active();
    ASSERT_EQ(wedge_count(a), wedge_count(b));
    ASSERT_EQ(sink_count(a), sink_count(b));
    ASSERT_EQ(a.group(dem::kSpheres).size(), b.group(dem::kSpheres).size());
    for (const char* name : {"corner_a", "corner_b", "corner_c"}) {
        for (std::size_t w = 0; w < wedge_count(a); ++w) {
            const auto p = a.group(kWedges).attribute(name).at<Float3>(w);
            const auto q = b.group(kWedges).attribute(name).at<Float3>(w);
            EXPECT_NEAR(p.x, q.x, 1e-5) << name << " " << w;
            EXPECT_NEAR(p.y, q.y, 1e-5) << name << " " << w;
            EXPECT_NEAR(p.z, q.z, 1e-5) << name << " " << w;
        }
    }
    EXPECT_EQ(stored.run.program, std::optional<std::string>("thesis"));
}

TEST(LabSphereScene, BadLabsphereSectionsNameThePath) {
    const std::string head =
        R"({"version": 1, "datasets": [{"name": "a", "materials": [{"name": "m", "density": 1, "stiffness": 500,
            "normal_damping": 0, "tangential_damping": 0, "friction": 0}],
            "labsphere": )";
    const auto load = [&](const std::string& section) {
        return scene::parse_scene(head + section + "}]}", "bad.json");
    };
    EXPECT_THAT([&] { load(R"({"wedges": [{"corners": [[0, 0, 0], [1, 0, 0]]}]})"); },
                ::testing::ThrowsMessage<Error>(::testing::HasSubstr(
                    "bad.json: datasets[0].labsphere.wedges[0].corners: expected 3 corners")));
    EXPECT_THAT([&] { load(R"({"sinks": [{"position": [0, 0, 0], "radius": -1}]})"); },
                ::testing::ThrowsMessage<Error>(
                    ::testing::HasSubstr("datasets[0].labsphere.sinks[0]: group 'sinks'")));
    EXPECT_THAT([&] { load(R"({"boundry": {}})"); },
                ::testing::ThrowsMessage<Error>(::testing::HasSubstr("unknown key 'boundry'")));
}

TEST(LabSphereScene, KernelFollowsTheReferenceAfter1_10_100Steps) {
    // The generated scene with its players thrown at the walls. Device and float reference do
    // the same operations in the same order; they differ by the rounding of sqrt/division and
    // of the dot/cross sums (~1 ulp per operation), which grows through the contacts. Measured
    // on PoCL after 100 steps: 1.7e-7 m in positions of size ~3.5, 3.6e-6 m/s in velocities of
    // ~4 m/s; the tolerances 1e-5 m and 1e-4 m/s leave a factor ~30 for other devices.
    MazeSettings settings;
    settings.seed = 11;
    settings.players = 4;
    const Maze maze = generate_maze(settings);
    auto sets = maze_data_sets(maze);
    auto& set = sets.active();
    auto& spheres = set.group(dem::kSpheres);
    // Players moved next to the southern cap wall of the start cell (latitude −50°, bowed
    // polewards) and the meridians at 0° and 60°, thrown at it (4 m/s) and across the shell
    // (±2 m/s), so walls, both boundary surfaces and each other all touch within 100 steps.
    const double latitude = -46 * std::numbers::pi / 180;
    const double longitudes[4] = {10, 25, 40, 52};
    const double shells[4] = {3.3, 3.7, 3.3, 3.7};
    for (std::size_t i = 0; i < 4; ++i) {
        const double lon = longitudes[i] * std::numbers::pi / 180;
        const Eigen::Vector3d out(std::cos(latitude) * std::cos(lon), std::sin(latitude),
                                  std::cos(latitude) * std::sin(lon));
        const Eigen::Vector3d south(std::sin(latitude) * std::cos(lon), -std::cos(latitude),
                                    std::sin(latitude) * std::sin(lon));
        const Eigen::Vector3d x = shells[i] * out;
        const Eigen::Vector3d v = 4.0 * south + (i % 2 ? 2.0 : -2.0) * out;
        spheres.attribute("position_low").set(i, Float3{});
        spheres.attribute("position").set(i, Float3{float(x.x()), float(x.y()), float(x.z())});
        spheres.attribute("velocity").set(i, Float3{float(v.x()), float(v.y()), float(v.z())});
    }
    auto system = dem::load_reference<float>(set);
    auto objects = load_labsphere<float>(set);
    prime(system, objects);
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    std::uint64_t done = 0;
    std::size_t wedge_touches = 0, boundary_touches = 0;  // sphere-steps, from the reference
    double worst_x = 0, worst_v = 0;
    for (const std::uint64_t checkpoint : {1u, 10u, 100u}) {
        for (; done < checkpoint; ++done) {
            labsphere::step(system, objects);
            for (std::size_t i = 0; i < system.size(); ++i) {
                for (std::size_t w = 0; w < objects.wedge_count(); ++w)
                    wedge_touches += wedge_contact(system, objects, i, w).touching();
                boundary_touches += inner_boundary_contact(system, objects, i).touching() ||
                                    outer_boundary_contact(system, objects, i).touching();
            }
        }
        simulator.run_iterations(checkpoint - simulator.steps());
        simulator.copy_to_host();
        const auto& group = simulator.data_sets().active().group(dem::kSpheres);
        for (std::size_t i = 0; i < group.size(); ++i) {
            const auto x = dem::centre(group, i);
            const auto v = group.attribute("velocity").at<Float3>(i);
            const auto reference = system.centre(i);
            const double vd[3] = {v.x, v.y, v.z};
            for (int c = 0; c < 3; ++c) {
                worst_x = std::max(worst_x, std::abs(x[c] - reference[c]));
                worst_v = std::max(worst_v, std::abs(vd[c] - system.velocity[i][c]));
                EXPECT_NEAR(x[c], reference[c], 1e-5) << "step " << checkpoint << " sphere " << i;
                EXPECT_NEAR(vd[c], system.velocity[i][c], 1e-4)
                    << "step " << checkpoint << " sphere " << i;
            }
        }
    }
    std::printf(
        "max |x - x_ref| = %.3g m, |v - v_ref| = %.3g m/s; %zu wedge and %zu boundary "
        "contact sphere-steps\n",
        worst_x, worst_v, wedge_touches, boundary_touches);
    // The comparison covered wedge and boundary contacts, not only free flight.
    EXPECT_GT(wedge_touches, 10u);
    EXPECT_GT(boundary_touches, 10u);
}

TEST(LabSphereScene, ThesisAndFusedProgramsAndRepeatedRunsGiveTheSameBits) {
    // Per-sphere gathers in a fixed order and integer capture counters: no run-to-run
    // variation, and the fused "forces" kernel feeds the LabSphere steps the same bits as the
    // separate force steps. 300 steps of the scene with its players thrown and two of them
    // starting next to a sink (captured on the way).
    const auto run = [](const std::string& program) {
        const Maze maze = generate_maze({.seed = 7});
        auto sets = maze_data_sets(maze);
        auto& spheres = sets.active().group(dem::kSpheres);
        spheres.attribute("velocity").set(0, Float3{3, -1, 2});
        const auto sink = maze.resting_point(maze.sink_cells[0]);
        spheres.attribute("position")
            .set(1, Float3{float(sink[0]) + 0.3f, float(sink[1]), float(sink[2])});
        dem::DemOptions options;
        options.program = program;
        dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets), options);
        simulator.run_iterations(300);
        simulator.copy_to_host();
        std::vector<std::byte> bytes;
        const auto& group = simulator.data_sets().active().group(dem::kSpheres);
        for (const char* name : {"position", "position_low", "velocity", "angular_velocity",
                                 "orientation", "force", "torque", "captured"}) {
            const auto& a = group.attribute(name);
            bytes.insert(bytes.end(), a.bytes(), a.bytes() + a.byte_size());
        }
        EXPECT_GE(simulator.labsphere()->captured_counts()[0], 1u);
        return bytes;
    };
    const auto thesis = run("thesis");
    EXPECT_EQ(thesis, run("thesis"));
    EXPECT_EQ(thesis, run("fused"));
}

TEST(LabSphereScene, FastProgramIsRefusedWithAClearMessage) {
    auto sets = maze_data_sets(generate_maze({}));
    dem::DemOptions options;
    options.program = "fast";
    EXPECT_THAT(
        [&] { dem::DemSimulator(viper::testing::test_context(), std::move(sets), options); },
        ::testing::ThrowsMessage<Error>(::testing::HasSubstr(
            "has LabSphere objects (wedges, sinks or a double-sphere boundary), which "
            "the fast program does not handle")));
}

TEST(LabSphereScene, PlainDemDataSetsHaveNoLabSphereSteps) {
    auto sets = testing::empty_set();
    dem::add_sphere(sets.active(), {.position = {0, 0, 0}});
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    EXPECT_EQ(simulator.labsphere(), nullptr);
    EXPECT_FALSE(has_labsphere_objects(simulator.data_sets().active()));
}

// The scripted player: every `kControlEvery` steps, gravity points (from the centre) at the
// cell the lowest-numbered free sphere should head for — the middle of its current cell until
// it came near it, then the next cell on the maze's path to the nearest sink. Spheres then roll
// along the outer sphere from cell to cell.
TEST(LabSphereScene, RotatingGravityDrivesEverySphereIntoASink) {
    // Seed 7: 2 x 6 cells, 2 sinks, 3 players. Measured on PoCL: all captured after 7200 steps;
    // seeds 1–9 took 7200–16650 steps. The bound, 20000 steps, is what a working steering
    // needs with margin; spheres stuck behind a wall or never captured fail it.
    MazeSettings settings;
    settings.seed = 7;
    settings.players = 3;
    settings.sinks = 2;
    const Maze maze = generate_maze(settings);
    auto sets = maze_data_sets(maze);
    dem::DemOptions options;
    options.program = "fused";
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets), options);
    constexpr int kControlEvery = 10;
    constexpr std::uint64_t kMaxSteps = 20000;
    const double near = 1.2;  // "came near the middle of its cell" (cells are ~2.5 m wide)
    std::size_t lead = SIZE_MAX, lead_cell = SIZE_MAX;
    bool heading_on = false;
    while (simulator.steps() < kMaxSteps) {
        simulator.copy_to_host();
        const auto& set = simulator.data_sets().active();
        const auto& group = set.group(dem::kSpheres);
        const auto& captured = group.attribute(kCaptured);
        std::size_t next_lead = SIZE_MAX;
        for (std::size_t i = 0; i < group.size() && next_lead == SIZE_MAX; ++i)
            if (captured.at<std::uint32_t>(i) == 0)
                next_lead = i;
        if (next_lead == SIZE_MAX)
            break;  // all captured
        const auto x = dem::centre(group, next_lead);
        const auto cell = maze.cell_of(x);
        if (next_lead != lead || cell != lead_cell)
            heading_on = false;
        lead = next_lead;
        lead_cell = cell;
        const auto rest = maze.resting_point(cell);
        if (std::hypot(x[0] - rest[0], x[1] - rest[1], x[2] - rest[2]) < near)
            heading_on = true;
        std::vector<std::size_t> best;
        for (const auto sink : maze.sink_cells) {
            const auto path = maze.path(cell, sink);
            if (best.empty() || path.size() < best.size())
                best = path;
        }
        const auto target = heading_on && best.size() > 1 ? best[1] : cell;
        const auto g = maze.cell_direction(target);
        const auto magnitude = static_cast<float>(maze.settings.gravity);
        simulator.submit(commands::SetParameter{
            "gravity",
            Float3{magnitude * static_cast<float>(g[0]), magnitude * static_cast<float>(g[1]),
                   magnitude * static_cast<float>(g[2])}});
        simulator.run_iterations(kControlEvery);
    }
    simulator.copy_to_host();
    const auto& set = simulator.data_sets().active();
    EXPECT_EQ(free_sphere_count(set), 0u) << "after " << simulator.steps() << " steps";
    const auto counts = simulator.labsphere()->captured_counts();
    EXPECT_EQ(counts[0] + counts[1], maze.settings.players);
    EXPECT_EQ(counts, captured_counts(set));
    RecordProperty("steps", static_cast<int>(simulator.steps()));
    std::printf("all %u spheres captured after %llu steps\n", maze.settings.players,
                static_cast<unsigned long long>(simulator.steps()));
}

}  // namespace
}  // namespace viper::labsphere
