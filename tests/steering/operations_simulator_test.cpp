// Specification: the steering operations reach the simulation. Each is submitted the way the
// Session does it, as a commands::Custom running apply_to_data in the simulator thread and then
// telling the simulator what changed; the DEM (every program), LabSphere and SPH simulators
// then simulate the changed data: doubled velocities, a split material that changes only the
// selected spheres' contacts, added and removed objects, gravity switched off, and repeat runs
// that agree bit for bit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "libcompute/steering/operations.hpp"
#include "operations_support.hpp"
#include "support/test_context.hpp"

namespace viper::steering {
namespace {

using ::testing::HasSubstr;

// Applies `command` in the simulator thread as the Session does; returns the reply, or the
// error message prefixed with "error: ".
std::string steer(Simulator& simulator, const Command& command, OperationState& state) {
    std::string reply;
    simulator.submit(commands::Custom{"steer", [&](Simulator& s) {
                                          try {
                                              auto& set = s.data_sets().active();
                                              const Applied a = apply_to_data(set, command, state);
                                              for (const auto& g : a.resized_groups)
                                                  s.objects_changed(set.group(g));
                                              for (const auto& p : a.changed_parameters)
                                                  s.parameter_changed(p);
                                              reply = a.reply;
                                          } catch (const Error& e) {
                                              reply = std::string("error: ") + e.what();
                                          }
                                      }});
    simulator.run_iterations(0);  // applies the pending commands
    return reply;
}

std::vector<std::byte> bytes(const Simulator& simulator, const char* group, const char* name) {
    const auto& a = simulator.data_sets().active().group(group).attribute(name);
    return {a.bytes(), a.bytes() + a.byte_size()};
}

// 64 spheres in free flight (no gravity, no walls, far apart) with random velocities.
DataSets free_flight() {
    DataSets sets;
    dem::StepParameters p;
    p.gravity = {0, 0, 0};
    p.dt = 1e-3;
    auto& set = dem::make_dem_data_set(sets.add("flight"), p);
    dem::add_material(set, {});
    std::mt19937_64 random(3);
    for (int i = 0; i < 64; ++i) {
        dem::Sphere s;
        s.position = {10.0 * (i % 4), 10.0 * (i / 4 % 4), 10.0 * (i / 16)};
        for (int c = 0; c < 3; ++c)
            s.velocity[c] = testing::uniform(random) - 0.5;
        dem::add_sphere(set, s);
    }
    set.capture_initial();
    return sets;
}

dem::DemOptions program(const std::string& name) {
    dem::DemOptions options;
    options.program = name;
    return options;
}

class EveryDemProgram : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDemProgram, DoublingTheSelectedVelocitiesMovesThemTwiceAsFar) {
    dem::DemSimulator simulator(viper::testing::test_context(), free_flight(), program(GetParam()));
    OperationState state;
    simulator.run_iterations(10);
    EXPECT_EQ(steer(simulator, Select{.type = "sphere", .count = 16}, state),
              "selected 16 of 64 spheres");
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(dem::kSpheres);
    std::vector<Float3> v0(spheres.attribute("velocity").values<Float3>().begin(),
                           spheres.attribute("velocity").values<Float3>().end());
    std::vector<dem::Double3> x0;
    for (std::size_t i = 0; i < 64; ++i)
        x0.push_back(dem::centre(spheres, i));
    EXPECT_EQ(steer(simulator, Modify{Target::Attribute, "velocity", Op::Mul, {2}}, state),
              "multiply velocity of 16 spheres");
    simulator.run_iterations(100);
    simulator.copy_to_host();
    const double t = 100 * double(1e-3f);
    for (std::size_t i = 0; i < 64; ++i) {
        const float k = i < 16 ? 2.f : 1.f;
        const Float3 v = spheres.attribute("velocity").at<Float3>(i);
        EXPECT_EQ(v, (Float3{v0[i].x * k, v0[i].y * k, v0[i].z * k})) << i;
        const auto x = dem::centre(spheres, i);
        // Free flight: x = x0 + v t to the float rounding of 100 position updates.
        EXPECT_NEAR(x[0], x0[i][0] + double(v.x) * t, 1e-5) << i;
        EXPECT_NEAR(x[1], x0[i][1] + double(v.y) * t, 1e-5) << i;
    }
}

// Two spheres resting with the same overlap on a floor, no gravity, no damping: each is pushed
// off with the pair stiffness of its material and the floor's and leaves with v = ξ √(k/m).
// Stiffening the selected sphere's material (shared with the other sphere and the floor: split
// first) speeds up the selected sphere only.
TEST_P(EveryDemProgram, ASplitMaterialChangesOnlyTheSelectedSpheresContacts) {
    const auto run = [&](bool stiffen) {
        DataSets sets;
        dem::StepParameters p;
        p.gravity = {0, 0, 0};
        p.dt = 1e-4;
        auto& set = dem::make_dem_data_set(sets.add("floor"), p);
        dem::add_material(set, {.density = 1000.f, .stiffness = 1e7f});
        dem::add_wall(set, {{0, 0, 0}, {0, 1, 0}, 0});
        dem::add_sphere(set, dem::Sphere{.position = {0, 0.49, 0}, .radius = 0.5});
        dem::add_sphere(set, dem::Sphere{.position = {5, 0.49, 0}, .radius = 0.5});
        dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets),
                                    program(GetParam()));
        OperationState state;
        steer(simulator, Select{.type = "sphere", .count = 1}, state);
        if (stiffen) {
            const auto reply = steer(
                simulator, Modify{Target::MaterialAttribute, "stiffness", Op::Mul, {4}}, state);
            EXPECT_THAT(reply, HasSubstr("1 split from unselected objects"));
            EXPECT_EQ(simulator.data_sets().active().materials().size(), 2u);
        }
        // A quarter period π/2 √(m/k) = 11 ms at k = 1e7: 300 steps of 0.1 ms see them leave.
        simulator.run_iterations(300);
        simulator.copy_to_host();
        const auto& v = simulator.data_sets().active().group(dem::kSpheres).attribute("velocity");
        return std::vector<Float3>(v.values<Float3>().begin(), v.values<Float3>().end());
    };
    const auto plain = run(false);
    const auto stiff = run(true);
    EXPECT_EQ(plain[1], stiff[1]);  // the unselected sphere bounces exactly as before
    // The selected one: k_pair from 1e7 to the harmonic mean of 4e7 and 1e7, 1.6e7, so
    // √1.6 = 1.26 times as fast (10% margin for the discrete release).
    const float expected = 0.01f * std::sqrt(1e7f / (4.f / 3.f * 3.14159265f * 0.125f * 1000.f));
    EXPECT_NEAR(plain[0].y, expected, 0.1 * expected);
    EXPECT_NEAR(stiff[0].y / plain[0].y, std::sqrt(1.6f), 0.1);
}

// Growing radii: the broad phase's cells and skin follow the largest radius, so spheres that
// touch only with their new radii find each other and repel.
TEST_P(EveryDemProgram, GrownRadiiMakeNewContacts) {
    DataSets sets;
    dem::StepParameters p;
    p.gravity = {0, 0, 0};
    p.dt = 1e-4;
    auto& set = dem::make_dem_data_set(sets.add("grow"), p);
    dem::add_material(set, {.density = 1000.f, .stiffness = 1e5f});
    dem::add_sphere(set, dem::Sphere{.position = {0, 0, 0}, .radius = 0.1});
    dem::add_sphere(set, dem::Sphere{.position = {0.9, 0, 0}, .radius = 0.1});
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets),
                                program(GetParam()));
    OperationState state;
    simulator.run_iterations(2);
    steer(simulator, Select{.type = "sphere"}, state);
    EXPECT_EQ(steer(simulator, Modify{Target::Attribute, "radius", Op::Assign, {0.5}}, state),
              "assign radius of 2 spheres");
    simulator.run_iterations(10);
    simulator.copy_to_host();
    const auto& v = simulator.data_sets().active().group(dem::kSpheres).attribute("velocity");
    // Overlap 0.1: F = k ξ = 1e4 N on m = 4/3 π 0.1³ 1000 = 4.19 kg (the mass stays), 2400 m/s²:
    // after 10 steps of 0.1 ms |v| ~ 2 m/s, apart along x (0.1 m/s: contact found at all).
    EXPECT_LT(v.at<Float3>(0).x, -0.1f);
    EXPECT_GT(v.at<Float3>(1).x, 0.1f);
}

TEST_P(EveryDemProgram, RemovedSpheresAreGoneAddedOnesFlyAndTheRunGoesOn) {
    const auto run = [&] {
        auto sets = free_flight();
        auto& set = sets.active();
        set.parameters().set("domain_min", Float3{-5, -5, -5});
        set.parameters().set("domain_max", Float3{40, 40, 40});
        set.parameters().set("gravity", Float3{0, -10, 0});
        dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets),
                                    program(GetParam()));
        OperationState state;
        simulator.run_iterations(5);
        EXPECT_EQ(
            steer(simulator,
                  Select{.type = "sphere",
                         .filter = Filter{Target::Attribute, "velocity", 0, Comparison::Larger, 0}},
                  state)
                .substr(0, 9),
            "selected ");
        const auto removed = steer(simulator, RemoveSelected{}, state);
        EXPECT_THAT(removed, HasSubstr("removed"));
        const auto& spheres = simulator.data_sets().active().group(dem::kSpheres);
        const std::size_t left = spheres.size();
        EXPECT_LT(left, 64u);
        EXPECT_GT(left, 0u);
        for (std::size_t i = 0; i < left; ++i)
            EXPECT_LE(spheres.attribute("velocity").at<Float3>(i).x, 0.f) << i;
        EXPECT_EQ(steer(simulator, AddObjects{.type = "sphere", .count = 8, .seed = 4}, state),
                  "added 8 spheres");
        EXPECT_EQ(steer(simulator, Gravity{GravityChange::Disable}, state),
                  "gravity disabled (was (0, -10, 0))");
        simulator.run_iterations(20);
        EXPECT_EQ(steer(simulator, Gravity{GravityChange::Enable}, state),
                  "gravity enabled: (0, -10, 0)");
        simulator.run_iterations(20);
        simulator.copy_to_host();
        EXPECT_EQ(spheres.size(), left + 8);
        // The new spheres start at rest: 20 steps without gravity, then 20 with, v = g · 20 dt.
        for (std::size_t i = left; i < left + 8; ++i)
            EXPECT_NEAR(spheres.attribute("velocity").at<Float3>(i).y, -10 * 20 * 1e-3, 1e-5);
        return bytes(simulator, dem::kSpheres, "position");
    };
    const auto first = run();
    EXPECT_EQ(first, run());  // the same commands: the same bits
}

INSTANTIATE_TEST_SUITE_P(Programs, EveryDemProgram, ::testing::Values("thesis", "fused", "fast"));

TEST(LabSphereSteering, WedgesAndSinksCanBeSelectedAndRemoved) {
    DataSets sets;
    dem::StepParameters p;
    p.dt = 1e-4;
    auto& set = dem::make_dem_data_set(sets.add("maze"), p);
    dem::add_material(set, {.density = 1000.f, .stiffness = 1e4f});
    labsphere::add_wedge(set, {{-1, 0, -1}, {1, 0, -1}, {0, 0, 1}, 0});
    labsphere::add_sink(set, {{5, 0, 5}, 0.5, 1, 1});
    dem::add_sphere(set, dem::Sphere{.position = {0, 1, 0}, .radius = 0.2});
    set.capture_initial();
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    ASSERT_NE(simulator.labsphere(), nullptr);
    OperationState state;
    EXPECT_EQ(steer(simulator, Select{}, state),
              "selected 1 of 1 sphere, 1 of 1 wedge, 1 of 1 sink");
    steer(simulator, Select{.type = "wedge"}, state);
    EXPECT_EQ(steer(simulator, RemoveSelected{}, state), "removed 1 wedge");
    steer(simulator, Select{.type = "sink"}, state);
    EXPECT_EQ(steer(simulator, RemoveSelected{}, state), "removed 1 sink");
    simulator.run_iterations(50);
    EXPECT_EQ(simulator.labsphere(), nullptr);  // nothing of LabSphere left to run
    simulator.copy_to_host();
    // The run went on (the sphere, far from where the wedge was, falls freely: v = g t).
    EXPECT_NEAR(
        simulator.data_sets().active().group(dem::kSpheres).attribute("velocity").at<Float3>(0).y,
        -9.81 * 50 * double(1e-4f), 1e-5);
}

DataSets dam_break() {
    DataSets sets;
    auto& set = sets.add("dam");
    sph::DamBreakSpec spec;
    spec.column_width = 0.04;
    spec.tank_length = 0.12;
    spec.tank_height = 0.1;
    sph::build_dam_break(set, spec);
    set.capture_initial();
    return sets;
}

class EverySphProgram : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySphProgram, SelectionModificationAddAndRemoveReachTheFluid) {
    const auto run = [&] {
        sph::SphOptions options;
        options.program = GetParam();
        sph::SphSimulator simulator(viper::testing::test_context(), dam_break(), options);
        OperationState state;
        simulator.run_iterations(10);
        const auto& fluid = simulator.data_sets().active().group(sph::kFluid);
        const std::size_t n = fluid.size();
        EXPECT_THAT(steer(simulator,
                          Select{.type = "sph_particle",
                                 .filter = Filter{Target::Attribute, "position", 1,
                                                  Comparison::Larger, 0.06}},
                          state),
                    HasSubstr("selected "));
        const std::size_t chosen = testing::selected(fluid).size();
        EXPECT_GT(chosen, 0u);
        EXPECT_LT(chosen, n);
        // An upward kick of the selected (the top of the column) only.
        EXPECT_THAT(
            steer(simulator, Modify{Target::Attribute, "velocity.y", Op::Assign, {0.5}}, state),
            HasSubstr("sph_particles"));
        simulator.run_iterations(1);
        simulator.copy_to_host();
        for (std::size_t i : testing::selected(fluid))
            EXPECT_GT(fluid.attribute("velocity").at<Float3>(i).y, 0.4f) << i;
        EXPECT_EQ(steer(simulator, RemoveSelected{}, state),
                  "removed " + std::to_string(chosen) + " sph_particles");
        EXPECT_EQ(
            steer(simulator, AddObjects{.type = "sph_particle", .count = 20, .seed = 2}, state),
            "added 20 sph_particles");
        EXPECT_EQ(fluid.size(), n - chosen + 20);
        // A new particle mass: every particle's mass attribute follows (the integrator's).
        steer(simulator, Modify{Target::Parameter, "particle_mass", Op::Mul, {1.01}}, state);
        simulator.run_iterations(20);
        simulator.copy_to_host();
        const float m = simulator.data_sets().active().parameters().as<float>("particle_mass");
        for (std::size_t i = 0; i < fluid.size(); ++i)
            EXPECT_EQ(fluid.attribute("mass").at<float>(i), m) << i;
        return bytes(simulator, sph::kFluid, "position");
    };
    const auto first = run();
    EXPECT_EQ(first, run());
}

INSTANTIATE_TEST_SUITE_P(Programs, EverySphProgram, ::testing::Values("readable", "fast"));

}  // namespace
}  // namespace viper::steering
