// Specification: the OpenCL DEM simulator integrates free flight exactly as velocity Verlet
// does, repeats itself bit for bit, and lets commands steer a running state.
#include "libcompute/simulators/dem/dem_simulator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "libcompute/runtime/error.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

DataSets one_data_set(const StepParameters& parameters, const Material& m = {}) {
    DataSets sets;
    auto& set = make_dem_data_set(sets.add("test"), parameters);
    add_material(set, m);
    return sets;
}

// A gas of spheres in a box with walls: a cubic lattice of spacing 1.0 with random radii in
// [0.4, 0.5) and random velocities (seeded), so there are contacts but no initial overlaps.
DataSets random_box(std::size_t n, double side, std::uint64_t seed) {
    StepParameters parameters;
    parameters.dt = 1e-4;
    parameters.domain_min = {0, 0, 0};
    parameters.domain_max = {side, side, side};
    // k = 1e7, m_eff ~ 150 kg: a 5 m/s impact overlaps ~ v sqrt(m_eff / k) = 0.02 (5% of R).
    auto sets = one_data_set(parameters, {1000.f, 1e7f, 2e4f, 2e4f, 0.4f});
    auto& set = sets.active();
    add_box_walls(set, {0, 0, 0}, {side, side, side});
    std::mt19937_64 random(seed);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
    const auto per_row = static_cast<std::size_t>(side);
    for (std::size_t i = 0; i < n; ++i) {
        Sphere s;
        s.radius = 0.4 + 0.1 * uniform();
        s.position = {0.5 + double(i % per_row), 0.5 + double(i / per_row % per_row),
                      0.5 + double(i / (per_row * per_row))};
        for (int c = 0; c < 3; ++c)
            s.velocity[c] = 10.0 * (uniform() - 0.5);
        add_sphere(set, s);
    }
    set.capture_initial();
    return sets;
}

std::vector<std::byte> attribute_bytes(DemSimulator& simulator, const char* name) {
    const auto& a = simulator.data_sets().active().group(kSpheres).attribute(name);
    return {a.bytes(), a.bytes() + a.byte_size()};
}

TEST(DemSimulator, FreeFallIsExactParabola) {
    // One sphere, no walls: velocity Verlet is exact for a constant force, so after n steps
    // v = g n dt and x = x0 + g (n dt)^2 / 2 up to float rounding of the sums (relative 1e-6 over
    // 100 steps of ~1e-7 relative error each; the compensated position keeps x to ~1e-7).
    StepParameters parameters;
    parameters.dt = 1e-3;
    parameters.gravity = {0, -10, 0};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {1000.25, 50, -3}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(100);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    const double t = 0.1;
    EXPECT_NEAR(spheres.attribute("velocity").at<Float3>(0).y, -10 * t, 1e-6 * 10 * t);
    const auto c = centre(spheres, 0);
    EXPECT_NEAR(c[0], 1000.25, 1e-9);
    EXPECT_NEAR(c[1], 50 - 5 * t * t, 1e-6);
    EXPECT_NEAR(c[2], -3, 1e-9);
    EXPECT_EQ(simulator.steps(), 100u);
    // Time sums the float dt the kernels use.
    EXPECT_DOUBLE_EQ(simulator.time(), 100 * double(1e-3f));
}

TEST(DemSimulator, TwoRunsOnOneDeviceAreBitIdentical) {
    std::vector<std::byte> first[3];
    for (int run = 0; run < 2; ++run) {
        DemSimulator simulator(testing::test_context(), random_box(512, 8.0, 5));
        simulator.run_iterations(300);  // up to 0.15 of travel: many collisions, some rebuilds
        simulator.copy_to_host();
        const auto& overlap =
            simulator.data_sets().active().group(kSpheres).attribute("max_overlap");
        std::size_t touching = 0;
        for (std::size_t i = 0; i < overlap.size(); ++i)
            touching += overlap.at<float>(i) > 0;
        EXPECT_GT(touching, 20u) << "too few contacts for a meaningful determinism check";
        EXPECT_GT(simulator.neighbour_builds(), 1u);
        const char* names[3] = {"position", "velocity", "angular_velocity"};
        for (int k = 0; k < 3; ++k) {
            auto bytes = attribute_bytes(simulator, names[k]);
            if (run == 0)
                first[k] = std::move(bytes);
            else
                EXPECT_TRUE(bytes == first[k]) << names[k] << " differs between runs";
        }
    }
}

TEST(DemSimulator, FusedForcesGiveTheSameBitsAsTheThesisSequence) {
    std::vector<std::byte> fused[4];
    const char* names[4] = {"position", "velocity", "angular_velocity", "torque"};
    for (const bool thesis : {false, true}) {
        DemSimulator simulator(testing::test_context(), random_box(512, 8.0, 5));
        simulator.control_sequence().program(thesis ? DemSimulator::thesis_program()
                                                    : DemSimulator::fused_program());
        simulator.run_iterations(100);
        simulator.copy_to_host();
        for (int k = 0; k < 4; ++k) {
            auto bytes = attribute_bytes(simulator, names[k]);
            if (!thesis)
                fused[k] = std::move(bytes);
            else
                EXPECT_TRUE(bytes == fused[k]) << names[k] << " differs between the programs";
        }
    }
}

TEST(DemSimulator, CommandsSteerTheDeviceState) {
    // Double every velocity with a command between iterations: the device continues from the
    // modified host values (copied down before, uploaded after the batch).
    StepParameters parameters;
    parameters.gravity = {0, 0, 0};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {0, 0, 0}, .velocity = {1, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(10);
    simulator.submit(commands::ModifyAttribute{kSpheres, "velocity.x", Op::Mul, 2.0f, {}});
    simulator.run_iterations(10);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    EXPECT_FLOAT_EQ(spheres.attribute("velocity").at<Float3>(0).x, 2.f);
    EXPECT_NEAR(centre(spheres, 0)[0], 10 * 1e-4 * 1 + 10 * 1e-4 * 2, 1e-9);
    EXPECT_TRUE(simulator.command_errors().empty());
}

TEST(DemSimulator, AddedSpheresJoinTheRun) {
    StepParameters parameters;
    parameters.gravity = {0, -1, 0};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {0, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(5);
    simulator.submit(commands::AddObjects{kSpheres, 3});
    for (std::size_t i = 1; i <= 3; ++i)  // apart from each other and from sphere 0
        simulator.submit(
            commands::SetAttributeElement{kSpheres, "position", i, Float3{3.f * float(i), 0, 0}});
    simulator.run_iterations(5);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    ASSERT_EQ(spheres.size(), 4u);
    // The new spheres (default values but the position: at rest, mass 1) fell freely for 5
    // steps: v = -g t.
    EXPECT_NEAR(spheres.attribute("velocity").at<Float3>(3).y, -5e-4, 1e-9);
    EXPECT_TRUE(simulator.command_errors().empty());
}

TEST(DemSimulator, SphereWithAMissingMaterialIsRefusedNamingIt) {
    auto sets = one_data_set({});
    auto& spheres = sets.active().group(kSpheres);
    spheres.add_objects(1);
    spheres.attribute("material").set(0, 5u);
    try {
        DemSimulator simulator(testing::test_context(), std::move(sets));
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("sphere 0 has material 5"));
    }
}

TEST(DemSimulator, ExcessiveOverlapStopsNamingStepAndSphere) {
    // Two spheres driven into each other at 100 m/s with a soft spring: the overlap passes 50%
    // of a radius within a few steps.
    StepParameters parameters;
    parameters.dt = 1e-3;
    parameters.gravity = {0, 0, 0};
    auto sets = one_data_set(parameters, {1000.f, 1.f, 0.f, 0.f, 0.f});
    add_sphere(sets.active(), Sphere{.position = {0, 0, 0}, .velocity = {100, 0, 0}});
    add_sphere(sets.active(), Sphere{.position = {1.01, 0, 0}, .velocity = {-100, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    try {
        simulator.run_iterations(100);
        FAIL() << "expected the run to stop";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("sphere 0 of 'spheres'"));
        EXPECT_THAT(error.what(), ::testing::HasSubstr("overlap of"));
        EXPECT_THAT(error.what(), ::testing::ContainsRegex("step [0-9]+"));
    }
    EXPECT_LT(simulator.steps(), 10u);
}

TEST(DemSimulator, NonFiniteStateStopsNamingTheSphere) {
    auto sets = one_data_set({});
    add_sphere(sets.active(), Sphere{.position = {0, 0, 0}});
    add_sphere(sets.active(), Sphere{.position = {5, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.submit(
        commands::SetAttributeElement{kSpheres, "velocity", 1, Float3{std::nanf(""), 0, 0}});
    try {
        simulator.run_iterations(5);
        FAIL() << "expected the run to stop";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("step 1: sphere 1"));
        EXPECT_THAT(error.what(), ::testing::HasSubstr("non-finite"));
    }
}

TEST(DemSimulator, SpheresLeavingTheDomainAreCountedNotDropped) {
    StepParameters parameters;
    parameters.gravity = {0, 0, 0};
    parameters.domain_min = {0, 0, 0};
    parameters.domain_max = {10, 10, 10};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {9.99, 5, 5}, .velocity = {100, 0, 0}});
    add_sphere(sets.active(), Sphere{.position = {5, 5, 5}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(10);
    EXPECT_EQ(simulator.spheres_outside_domain(), 1u);
    simulator.copy_to_host();
    EXPECT_EQ(simulator.data_sets().active().group(kSpheres).size(), 2u);
}

// A read-only command (commands::Read, the viewer's snapshot) every step: the simulator copies its
// state to the host and uploads nothing, so the run continues on its device state — the same bits
// as a run without the reads and no extra neighbour-list build — and the read sees that state.
// An ordinary Custom may change the data: after it the lists are built again (the thesis program
// invalidates its rebuild schedule, the fast one enters again from the data model).
TEST(DemSimulator, ReadCommandsLeaveTheRunAsItWas) {
    constexpr int kSteps = 300;  // up to 0.15 of travel: a few rebuilds (see above)
    enum class Commands { None, Read, Custom };
    struct Run {
        std::vector<std::byte> position, velocity, angular_velocity, read_position;
        std::uint64_t builds = 0;
    };
    for (const char* program : {"thesis", "fast"}) {
        const auto run = [program](Commands commands) {
            DemOptions options;
            options.program = program;
            DemSimulator simulator(testing::test_context(), random_box(512, 8.0, 5), options);
            Run result;
            const auto read = [&result](const Simulator& s) {
                const auto& a = s.data_sets().active().group(kSpheres).attribute("position");
                result.read_position.assign(a.bytes(), a.bytes() + a.byte_size());
            };
            for (int step = 0; step < kSteps; ++step) {
                if (commands == Commands::Read)
                    simulator.submit(commands::Read{"snapshot", read});
                else if (commands == Commands::Custom)
                    simulator.submit(commands::Custom{"no-op", [](Simulator&) {}});
                simulator.run_iterations(1);
            }
            simulator.submit(commands::Read{"last snapshot", read});
            simulator.run_iterations(0);
            result.builds = simulator.neighbour_builds();
            simulator.copy_to_host();
            result.position = attribute_bytes(simulator, "position");
            result.velocity = attribute_bytes(simulator, "velocity");
            result.angular_velocity = attribute_bytes(simulator, "angular_velocity");
            return result;
        };
        const Run none = run(Commands::None), read = run(Commands::Read);
        EXPECT_TRUE(read.position == none.position) << program;
        EXPECT_TRUE(read.velocity == none.velocity) << program;
        EXPECT_TRUE(read.angular_velocity == none.angular_velocity) << program;
        EXPECT_TRUE(read.read_position == none.position) << program << ": the read saw the state";
        EXPECT_EQ(read.builds, none.builds) << program;
        EXPECT_GT(none.builds, 1u) << program << ": lists rebuilt as spheres move";
        EXPECT_LT(none.builds, kSteps / 2) << program << ": the skin spares most builds";
        EXPECT_GE(run(Commands::Custom).builds, std::uint64_t{kSteps}) << program;
    }
}

}  // namespace
}  // namespace viper::dem
