// Specification: the fast program (one vectorised kernel per step over a structure-of-arrays
// state, dem_fast_step.hpp) computes what the thesis program computes — bit for bit, for every
// attribute the step writes — and everything around the step (commands between iterations,
// copy_to_host, guards, program switches, added spheres) works with it as with the thesis one.
//
// Tolerance: none. The fast kernel evaluates the operations of dem.cl, contact_model.h and
// velocity_verlet.cl per component in the same order with FP_CONTRACT OFF, sums each sphere's
// contacts in the order of its (canonical, ascending) neighbour list and then its walls in
// ascending order, so on one device both programs round identically. A lane mix-up, a missed
// or doubled contact or a different summation order shows up as differing bits at once.
#include "libcompute/simulators/dem/dem_fast_step.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "simulators/dem/dem_scenarios.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

// Every attribute the step writes.
const char* const kStepAttributes[] = {"position",         "position_low", "velocity",
                                       "angular_velocity", "orientation",  "force",
                                       "torque",           "max_overlap"};

using Snapshot = std::vector<std::vector<std::byte>>;

Snapshot snapshot(DemSimulator& simulator) {
    simulator.copy_to_host();
    Snapshot s;
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    for (const char* name : kStepAttributes) {
        const auto& a = spheres.attribute(name);
        s.emplace_back(a.bytes(), a.bytes() + a.byte_size());
    }
    return s;
}

// The first attribute and sphere whose bits differ, or "" when all agree.
std::string first_difference(const Snapshot& fast, const Snapshot& thesis, std::size_t spheres) {
    for (std::size_t a = 0; a < fast.size(); ++a) {
        if (fast[a].size() != thesis[a].size())
            return std::string(kStepAttributes[a]) + ": sizes differ";
        if (fast[a] == thesis[a])
            continue;
        const std::size_t per = fast[a].size() / std::max<std::size_t>(spheres, 1);
        for (std::size_t i = 0; i < spheres; ++i)
            if (std::memcmp(fast[a].data() + i * per, thesis[a].data() + i * per, per) != 0)
                return std::string(kStepAttributes[a]) + " of sphere " + std::to_string(i);
    }
    return "";
}

DataSets one_set(DataSet set) {
    DataSets sets;
    sets.add(std::move(set));
    return sets;
}

DemOptions with_program(const std::string& program, unsigned width = 16,
                        bool spatial_order = true) {
    DemOptions options;
    options.program = program;
    options.fast_step_width = width;
    options.fast_spatial_order = spatial_order;
    return options;
}

// Runs both programs from the same data set and compares all step attributes after each count
// of steps in `checkpoints` (cumulative).
void expect_same_bits(const DataSet& scene, const std::vector<int>& checkpoints,
                      unsigned width = 16, bool spatial_order = true) {
    DemSimulator thesis(testing::test_context(), one_set(scene.deep_copy(scene.name())),
                        with_program("thesis"));
    DemSimulator fast(testing::test_context(), one_set(scene.deep_copy(scene.name())),
                      with_program("fast", width, spatial_order));
    const auto spheres = scene.group(kSpheres).size();
    int done = 0;
    for (const int steps : checkpoints) {
        thesis.run_iterations(steps - done);
        fast.run_iterations(steps - done);
        done = steps;
        EXPECT_EQ(first_difference(snapshot(fast), snapshot(thesis), spheres), "")
            << "after " << steps << " steps";
        EXPECT_EQ(fast.steps(), thesis.steps());
        EXPECT_EQ(fast.time(), thesis.time());
        EXPECT_EQ(fast.spheres_outside_domain(), thesis.spheres_outside_domain());
        // The same rebuild decisions (the skin rule on the same positions), plus the fast
        // program's own build when it takes over from the lists the start built for x(0).
        EXPECT_EQ(fast.neighbour_builds(), thesis.neighbour_builds() + 1) << "after " << steps;
    }
}

class FastStepOnVerificationScenes : public ::testing::TestWithParam<scenarios::NamedScene> {};

// Random, dense-lattice, polydisperse and wall-contact scenes near the origin and near 1000:
// two materials, rotation and friction, walls of every orientation.
TEST_P(FastStepOnVerificationScenes, GivesTheBitsOfTheThesisProgramAfter1_10_100Steps) {
    expect_same_bits(scenarios::build(GetParam()), {1, 10, 100});
}

INSTANTIATE_TEST_SUITE_P(Scenes, FastStepOnVerificationScenes,
                         ::testing::ValuesIn(scenarios::verification_scenes()),
                         [](const auto& scene) { return scene.param.name; });

TEST(FastStep, EightLanesGiveTheSameBitsAsSixteen) {
    expect_same_bits(scenarios::build(scenarios::verification_scenes()[0]), {10}, 8);
}

// Groups of 16 with a partly filled last group: 1, 7 and 17 spheres (padding lanes must never
// touch anything), touching each other and the walls of their box (the wall-contact scene has
// no room for 17 spheres, so it runs with 1 and 7).
TEST(FastStep, SphereCountsThatAreNoMultipleOfTheWidth) {
    for (const std::size_t count : {1u, 7u, 17u}) {
        scenarios::SceneOptions options;
        options.count = count;
        options.contact_fraction = 0.8;
        SCOPED_TRACE(count);
        if (count < 10)
            expect_same_bits(scenarios::wall_contact_scene(options), {1, 50});
        options.packing = 0.1;  // few spheres: a roomier box
        expect_same_bits(scenarios::random_scene(options), {1, 50});
    }
}

// A simple cubic lattice of n³ spheres (R = 0.5 m, m = 1 kg), built row by row as the
// benchmark's (bench/dem_benchmark.cpp), spacing 0.999 m (slightly pressed), in a box of walls
// pressing on the outer layer, with random velocities and spins: 6 contacts per inner sphere.
// several_materials: two sphere materials in a checkerboard and a third for the walls (every
// pair-table entry), else one material for all (the benchmark's case).
DataSet cubic_lattice(int n, bool several_materials = true) {
    StepParameters parameters;
    parameters.dt = 1e-4;
    const double spacing = 0.999, extent = n * spacing;
    parameters.domain_max = {extent, extent, extent};
    DataSet set("cubic lattice");
    make_dem_data_set(set, parameters);
    add_material(set, {1000.f, 1e5f, 10.f, 10.f, 0.5f});
    if (several_materials) {
        add_material(set, {1000.f, 2e5f, 20.f, 5.f, 0.3f});
        add_material(set, {1000.f, 5e4f, 10.f, 10.f, 0.2f});
    }
    add_box_walls(set, {0, 0, 0}, {extent, extent, extent}, several_materials ? 2 : 0);
    std::mt19937_64 random(3);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53 - 0.5; };
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                add_sphere(
                    set, Sphere{.position = {(x + 0.5) * spacing, (y + 0.5) * spacing,
                                             (z + 0.5) * spacing},
                                .velocity = {0.1 * uniform(), 0.1 * uniform(), 0.1 * uniform()},
                                .angular_velocity = {uniform(), uniform(), uniform()},
                                .mass = 1,
                                .material = several_materials ? std::uint32_t(x + y + z) % 2 : 0u});
    return set;
}

// The order of the spheres in memory does not decide how a group loads its neighbours: the fast
// program re-sorts its state into spatial order at every list build, so a lattice stored in
// random order has its groups load neighbours with vector loads as the lattice built row by row
// does. Its lists (ascending id) then do not ascend in slots, and it sums through ranked
// accumulators, keeping each sphere's summation order; without the re-sort it gathers lane by
// lane. Every way gives the thesis program's bits.
TEST(FastStep, SpheresInAnyMemoryOrderAreSortedAndKeepTheirSummationOrder) {
    const auto ordered = cubic_lattice(10);
    auto shuffled = ordered.deep_copy("shuffled");
    auto& spheres = shuffled.group(kSpheres);
    std::vector<std::size_t> order(spheres.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::mt19937_64 random(11);  // Fisher–Yates with our own index mapping: the same everywhere
    for (std::size_t i = order.size() - 1; i > 0; --i)
        std::swap(order[i], order[random() % (i + 1)]);
    for (Attribute& a : spheres.attributes()) {
        const std::vector<std::byte> old(a.bytes(), a.bytes() + a.byte_size());
        for (std::size_t i = 0; i < order.size(); ++i)
            std::memcpy(a.bytes() + i * a.stride(), old.data() + order[i] * a.stride(),
                        a.element_size());
        a.mark_dirty(0, spheres.size());
    }
    expect_same_bits(cubic_lattice(10, false), {1, 20});  // one material: hoisted parameters
    const auto groups = (spheres.size() + 15) / 16;
    for (const DataSet* scene : {&ordered, static_cast<const DataSet*>(&shuffled)})
        for (const bool spatial_order : {true, false}) {
            SCOPED_TRACE(scene->name() + (spatial_order ? ", re-sorted" : ", as stored"));
            expect_same_bits(*scene, {1, 20}, 16, spatial_order);
            DemSimulator fast(testing::test_context(), one_set(scene->deep_copy("s")),
                              with_program("fast", 16, spatial_order));
            fast.run_iterations(1);
            const auto counts = fast.fast_step_driver()->group_counts();
            EXPECT_EQ(counts.groups, groups);
            if (scene == &shuffled && !spatial_order) {
                EXPECT_LT(counts.ordered, groups / 4);
                continue;
            }
            EXPECT_GT(counts.ordered, groups * 3 / 4);
            if (scene == &ordered)
                EXPECT_EQ(counts.ranked, 0u);  // the lattice's own order is the spatial one
            else
                EXPECT_GT(counts.ranked, groups * 3 / 4);
        }
}

// Fast random spheres (a gas that keeps colliding, two materials, polydisperse, at 1000 m from
// the origin) rebuild their lists every few steps: each build re-sorts the state into a new
// order, and the bits and the rebuild decisions stay those of the thesis program.
TEST(FastStep, EveryRebuildReSortsAndKeepsTheBits) {
    scenarios::SceneOptions options;
    options.count = 1500;
    options.speed = 6.0;  // fast enough for 10 or more rebuilds in 300 steps
    options.radius_ratio = 1.5;
    options.offset = {1000, 1000, 1000};
    const auto scene = scenarios::random_scene(options);
    expect_same_bits(scene, {50, 150, 300});
    DemSimulator fast(testing::test_context(), one_set(scene.deep_copy("s")), with_program("fast"));
    fast.run_iterations(300);
    EXPECT_GE(fast.neighbour_builds(), 10u);
}

TEST(FastStep, CommandsBetweenIterationsTakeEffect) {
    // One sphere in free flight: doubling its velocity after 10 steps gives x = 10 dt v + 10 dt 2v
    // (as DemSimulator.CommandsSteerTheDeviceState for the thesis program).
    StepParameters parameters;
    parameters.gravity = {0, 0, 0};
    DataSets sets;
    auto& set = make_dem_data_set(sets.add("test"), parameters);
    add_material(set, {});
    add_sphere(set, Sphere{.position = {0, 0, 0}, .velocity = {1, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets), with_program("fast"));
    simulator.run_iterations(10);
    simulator.submit(commands::ModifyAttribute{kSpheres, "velocity.x", Op::Mul, 2.0f, {}});
    simulator.run_iterations(10);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    EXPECT_FLOAT_EQ(spheres.attribute("velocity").at<Float3>(0).x, 2.f);
    EXPECT_NEAR(centre(spheres, 0)[0], 10 * 1e-4 * 1 + 10 * 1e-4 * 2, 1e-9);
    EXPECT_TRUE(simulator.command_errors().empty());
}

TEST(FastStep, CommandsGiveTheSameStateAsWithTheThesisProgram) {
    // Doubled velocities, a new gravity, added spheres, then a reset of the data set and a few
    // more steps: both programs end in the same bits.
    const auto scene = scenarios::build(scenarios::verification_scenes()[0]);
    Snapshot results[2];
    for (const bool fast_program : {false, true}) {
        auto copy = scene.deep_copy("s");
        copy.capture_initial();  // for the reset
        DemSimulator simulator(testing::test_context(), one_set(std::move(copy)),
                               with_program(fast_program ? "fast" : "thesis"));
        simulator.run_iterations(20);
        simulator.submit(commands::ModifyAttribute{kSpheres, "velocity", Op::Mul, 2.0f, {}});
        simulator.submit(commands::SetParameter{"gravity", Float3{1, -20, 0}});
        simulator.run_iterations(20);
        simulator.submit(commands::Reset{});
        simulator.run_iterations(5);
        EXPECT_EQ(simulator.steps(), 45u);
        results[fast_program] = snapshot(simulator);
        EXPECT_TRUE(simulator.command_errors().empty());
    }
    EXPECT_EQ(first_difference(results[1], results[0], scene.group(kSpheres).size()), "");
}

TEST(FastStep, AddedSpheresJoinTheRunAsWithTheThesisProgram) {
    // As DemSimulator.AddedSpheresJoinTheRun: three spheres added after 5 steps (17 in all: a
    // second group of 16 appears).
    Snapshot results[2];
    for (const bool fast_program : {false, true}) {
        StepParameters parameters;
        parameters.gravity = {0, -1, 0};
        DataSets sets;
        auto& set = make_dem_data_set(sets.add("test"), parameters);
        add_material(set, {});
        for (int k = 0; k < 14; ++k)
            add_sphere(set, Sphere{.position = {0, 0, 3.0 * k}});
        DemSimulator simulator(testing::test_context(), std::move(sets),
                               with_program(fast_program ? "fast" : "thesis"));
        simulator.run_iterations(5);
        simulator.submit(commands::AddObjects{kSpheres, 3});
        for (std::size_t i = 14; i < 17; ++i)  // apart from each other and the others
            simulator.submit(commands::SetAttributeElement{kSpheres, "position", i,
                                                           Float3{3.f * float(i), 0, 0}});
        simulator.run_iterations(5);
        results[fast_program] = snapshot(simulator);
        const auto& spheres = simulator.data_sets().active().group(kSpheres);
        ASSERT_EQ(spheres.size(), 17u);
        // The new spheres (at rest, mass 1) fell freely for 5 steps: v = -g t.
        EXPECT_NEAR(spheres.attribute("velocity").at<Float3>(16).y, -5e-4, 1e-9);
    }
    EXPECT_EQ(first_difference(results[1], results[0], 17), "");
}

TEST(FastStep, SwitchingProgramsMidRunKeepsTheBits) {
    // thesis → fast → fused → fast in steps of 15 gives the bits of 60 thesis steps: the state
    // passes between the data model and the fast step's own buffers exactly.
    const auto scene = scenarios::build(scenarios::verification_scenes()[5]);  // walls
    DemSimulator thesis(testing::test_context(), one_set(scene.deep_copy("a")),
                        with_program("thesis"));
    thesis.run_iterations(60);
    DemSimulator mixed(testing::test_context(), one_set(scene.deep_copy("b")),
                       with_program("thesis"));
    for (const char* program : {"thesis", "fast", "fused", "fast"}) {
        mixed.control_sequence().program(DemSimulator::program_named(program));
        mixed.run_iterations(15);
    }
    EXPECT_EQ(first_difference(snapshot(mixed), snapshot(thesis), scene.group(kSpheres).size()),
              "");
    EXPECT_EQ(mixed.steps(), 60u);
}

// The run stops with the same message: the failing step, the sphere and the overlap.
TEST(FastStep, ExcessiveOverlapIsReportedAsByTheThesisProgram) {
    StepParameters parameters;
    parameters.dt = 1e-3;
    parameters.gravity = {0, 0, 0};
    std::string messages[2];
    for (const bool fast_program : {false, true}) {
        DataSets sets;
        auto& set = make_dem_data_set(sets.add("test"), parameters);
        add_material(set, {1000.f, 1.f, 0.f, 0.f, 0.f});
        for (int k = 0; k < 20; ++k)  // sphere 18 and 19 collide; the others fly apart
            add_sphere(set, Sphere{.position = {0, 3.0 * k, 0}, .velocity = {0, 0, -1}});
        add_sphere(set, Sphere{.position = {0, -5, 0}, .velocity = {100, 0, 0}});
        add_sphere(set, Sphere{.position = {1.01, -5, 0}, .velocity = {-100, 0, 0}});
        DemSimulator simulator(testing::test_context(), std::move(sets),
                               with_program(fast_program ? "fast" : "thesis"));
        try {
            simulator.run_iterations(100);
            ADD_FAILURE() << "expected the run to stop";
        } catch (const Error& error) {
            messages[fast_program] = error.what();
        }
    }
    EXPECT_THAT(messages[1], ::testing::HasSubstr("sphere 20 of 'spheres'"));
    EXPECT_THAT(messages[1], ::testing::HasSubstr("overlap of"));
    // The same after the name of the step that stopped it ("fast step", "check for failures").
    EXPECT_EQ(messages[1].substr(messages[1].find(": step")),
              messages[0].substr(messages[0].find(": step")));
}

// The step skips the overlap division for contacts below 0.999 of the limit (the guard cannot
// fail there): a pair closing at 0.05 m/s with a soft spring takes about 100 steps to reach
// 50% of a radius and crosses the last 0.1% of the limit over several steps, so both sides of
// the skip are taken; the run stops at the same step, for the same sphere, as the thesis run.
TEST(FastStep, OverlapCreepingPastTheLimitStopsAtTheSameStep) {
    StepParameters parameters;
    parameters.dt = 1e-3;
    parameters.gravity = {0, 0, 0};
    std::string messages[2];
    std::uint64_t steps[2] = {0, 0};
    for (const bool fast_program : {false, true}) {
        DataSets sets;
        auto& set = make_dem_data_set(sets.add("test"), parameters);
        add_material(set, {1000.f, 1.f, 0.f, 0.f, 0.f});
        add_sphere(set, Sphere{.position = {0, 0, 0}, .velocity = {0.025, 0, 0}});
        add_sphere(set, Sphere{.position = {0.755, 0, 0}, .velocity = {-0.025, 0, 0}});
        DemSimulator simulator(testing::test_context(), std::move(sets),
                               with_program(fast_program ? "fast" : "thesis"));
        try {
            simulator.run_iterations(300);
            ADD_FAILURE() << "expected the run to stop";
        } catch (const Error& error) {
            messages[fast_program] = error.what();
        }
        steps[fast_program] = simulator.steps();
    }
    EXPECT_GE(steps[0], 95u);  // overlap 0.245 + 0.00005 per step: 0.999 of the limit at ~95
    EXPECT_EQ(steps[1], steps[0]);
    ASSERT_NE(messages[1].find(": step"), std::string::npos);
    EXPECT_EQ(messages[1].substr(messages[1].find(": step")),
              messages[0].substr(messages[0].find(": step")));
}

TEST(FastStep, NonFiniteVelocityIsReported) {
    StepParameters parameters;
    DataSets sets;
    auto& set = make_dem_data_set(sets.add("test"), parameters);
    add_material(set, {});
    for (int k = 0; k < 9; ++k)
        add_sphere(set, Sphere{.position = {3.0 * k, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets), with_program("fast"));
    simulator.run_iterations(3);
    simulator.submit(commands::SetAttributeElement{
        kSpheres, "velocity", 8, Float3{0, std::numeric_limits<float>::infinity(), 0}});
    try {
        simulator.run_iterations(3);
        ADD_FAILURE() << "expected the run to stop";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("step 4: sphere 8 of 'spheres'"));
        EXPECT_THAT(error.what(), ::testing::HasSubstr("non-finite"));
    }
}

// Two spheres on one point (the scene reader refuses that; a command or a bug can still make
// it) overlap fully, R_i + R_j = 200% of a radius: every program stops at the first step, as for
// any overlap above the limit, instead of letting them fall as one with "max overlap 0%". The
// CPU reference measures the same overlap and, like the kernels, gives the pair no force (no
// normal exists). Exact expectations: 1.0 / 0.5 = 2 is exact in float and double.
TEST(FastStep, CoincidentSpheresStopEveryProgramAsTheReferenceMeasures) {
    const auto scene = [] {
        StepParameters parameters;  // gravity on: unguarded, the pair would fall together
        DataSets sets;
        auto& set = make_dem_data_set(sets.add("test"), parameters);
        add_material(set, {});
        for (int k = 0; k < 9; ++k)  // spheres 0..8 apart; 9 sits on 4
            add_sphere(set, Sphere{.position = {3.0 * k, 0, 0}});
        add_sphere(set, Sphere{.position = {12.0, 0, 0}});
        return sets;
    };
    const auto initial = scene();
    auto system = load_reference<double>(initial.active());
    EXPECT_EQ(max_overlap_ratio(system), 2.0);
    const auto contact = sphere_contact(system, 4, 9);
    EXPECT_EQ(contact.overlap, 1.0);
    EXPECT_TRUE(contact.coincident);
    EXPECT_FALSE(contact.touching());  // no force: no direction to push along
    EXPECT_EQ(contact.force.norm(), 0.0);

    std::string messages[3];
    const char* const programs[] = {"thesis", "fused", "fast"};
    for (int p = 0; p < 3; ++p) {
        DemSimulator simulator(testing::test_context(), scene(), with_program(programs[p]));
        try {
            simulator.run_iterations(10);
            ADD_FAILURE() << programs[p] << ": expected the run to stop";
        } catch (const Error& error) {
            messages[p] = error.what();
        }
        EXPECT_EQ(simulator.steps(), 1u) << programs[p];
        simulator.copy_to_host();
        const auto& overlap =
            simulator.data_sets().active().group(kSpheres).attribute("max_overlap");
        EXPECT_EQ(overlap.at<float>(4), 2.0f) << programs[p];
        EXPECT_EQ(overlap.at<float>(9), 2.0f) << programs[p];
    }
    EXPECT_THAT(messages[0], ::testing::HasSubstr("step 1: sphere 4 of 'spheres': overlap of 200"));
    for (int p = 1; p < 3; ++p) {
        ASSERT_NE(messages[p].find(": step"), std::string::npos) << messages[p];
        EXPECT_EQ(messages[p].substr(messages[p].find(": step")),
                  messages[0].substr(messages[0].find(": step")));
    }
}

// Lists are canonical whichever method builds them, with its own rebuild rule (every step
// without offset for binning and projected_grid): the fast program over each gives the thesis
// program's bits (the thesis program with the default method).
TEST(FastStep, EveryBroadphaseMethodGivesTheSameBits) {
    const auto scene = scenarios::build(scenarios::verification_scenes()[5]);  // walls
    DemSimulator thesis(testing::test_context(), one_set(scene.deep_copy("t")),
                        with_program("thesis"));
    thesis.run_iterations(20);
    const auto expected = snapshot(thesis);
    for (const auto& method : broadphase_names()) {
        SCOPED_TRACE(method);
        auto options = with_program("fast");
        options.broadphase = method;
        DemSimulator fast(testing::test_context(), one_set(scene.deep_copy("f")), options);
        fast.run_iterations(20);
        EXPECT_EQ(first_difference(snapshot(fast), expected, scene.group(kSpheres).size()), "");
    }
}

TEST(FastStep, UnknownProgramIsRefusedNamingTheKnownOnes) {
    try {
        DemSimulator::program_named("fastest");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(),
                    ::testing::HasSubstr("'fastest' is unknown (thesis, fused, fast)"));
    }
}

// The scene's "run.program" chooses the program (docs/scene-format.md); `viper run --program`
// overrides it.
TEST(FastStep, SceneRunSectionNamesTheProgram) {
    const auto scene_with_run = [](const std::string& run) {
        return R"({ "version": 1, "name": "test", "datasets": [ { "name": "box",
            "parameters": { "dt": 1e-4 },
            "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 } ],
            "groups": [] } ], "run": )" +
               run + "}";
    };
    const auto scene = scene::parse_scene(scene_with_run(R"({ "program": "fast" })"), "s.json");
    EXPECT_EQ(scene.run.program, std::optional<std::string>("fast"));
    try {
        scene::parse_scene(scene_with_run(R"({ "program": "fastest" })"), "s.json");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("unknown program 'fastest'"));
    }
}

}  // namespace
}  // namespace viper::dem
