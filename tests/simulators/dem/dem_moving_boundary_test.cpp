// Specification: the DEM's walls move with the boundary (thesis §6.4 "move boundary";
// libcompute/simulators/particle/moving_boundary.hpp) on every program, and their contacts see the
// velocity the movement implies:
//   - a sphere at rest on a floor that slides along itself ends rolling at 2/7 of the floor's
//     speed (in the floor's frame this is the sliding sphere of dem_kernel_analytic_test, which
//     ends rolling at 5/7 of its initial speed);
//   - a floor pulled up by the spring lifts the sphere resting on it by exactly the offset;
//   - each program advances the boundary once per step, as the host spring does;
//   - a restart from a checkpoint taken mid-motion repeats the uninterrupted run bit for bit.
// The moving-walls verification scene (dem_scenarios.hpp) also runs in the thesis-vs-fast bit
// comparison (dem_fast_step_test), the kernel-vs-reference bounds (dem_kernel_vs_reference_test)
// and the float-vs-double model (dem_reference_precision_test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/particle/moving_boundary.hpp"
#include "simulators/dem/dem_scenarios.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

std::unique_ptr<DemSimulator> simulate(DataSets sets, const std::string& program,
                                       bool prime_forces = true) {
    DemOptions options;
    options.program = program;
    options.prime_forces = prime_forces;
    return std::make_unique<DemSimulator>(testing::test_context(), std::move(sets), options);
}

std::unique_ptr<DemSimulator> simulate(DataSet data_set, const std::string& program) {
    DataSets sets;
    sets.add(std::move(data_set));
    return simulate(std::move(sets), program);
}

struct Case {
    std::string program;
    Double3 offset;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    const auto& o = info.param.offset;
    return info.param.program + (o[0] != 0 ? "AtX1000" : o[1] != 0 ? "AtY1000" : "AtOrigin");
}

const auto kCases = ::testing::Values(Case{"thesis", {0, 0, 0}}, Case{"fast", {0, 0, 0}},
                                      Case{"thesis", {1000, 0, 0}}, Case{"fast", {1000, 0, 0}},
                                      Case{"thesis", {0, 1000, 0}}, Case{"fast", {0, 1000, 0}});

// A boundary that moves at `velocity` for good: the target lies far along it and the speed
// limit is its length, so every step's spring velocity is clamped back to exactly `velocity`.
void move_at_constant_velocity(Parameters& parameters, const Float3& velocity, float speed) {
    parameters.set("boundary_velocity", velocity);
    parameters.set("boundary_target", Float3{1e3f * velocity.x / speed, 1e3f * velocity.y / speed,
                                             1e3f * velocity.z / speed});
    parameters.set("boundary_max_speed", speed);
}

class ConveyorFloor : public ::testing::TestWithParam<Case> {};

TEST_P(ConveyorFloor, ASphereAtRestEndsRollingAtTwoSeventhsOfTheFloorSpeed) {
    // The sliding sphere (v0 = 1 m/s on a still floor) seen from a floor moving at -v0: at rest
    // at first, it slides until it rolls on the floor at 5/7 v0 relative to it, i.e. at
    // -v0 + 5/7 v0 = -2/7 v0. Gravity is normal to the floor's motion, so the two are the
    // same motion (Galilean invariance); the tolerances are the sliding test's: 3e-5 on the
    // relative rolling speed (float velocities round at every Coulomb kick), 1e-6 on ωR / v_rel.
    scenarios::SlidingOptions o;
    o.offset = GetParam().offset;
    DataSet scene = scenarios::sliding_sphere(o);
    scene.group(kSpheres).attribute("velocity").set(0, Float3{});
    const float v0 = static_cast<float>(o.speed);
    move_at_constant_velocity(scene.parameters(), Float3{-v0, 0, 0}, v0);
    auto simulator = simulate(std::move(scene), GetParam().program);
    simulator->run_iterations(1000);  // ≈ 2 t_r, as the sliding test
    simulator->copy_to_host();
    const auto& set = simulator->data_sets().active();
    const auto& spheres = set.group(kSpheres);
    const auto boundary = read_moving_boundary(set.parameters());
    ASSERT_EQ(boundary.velocity.x, -v0) << "the floor kept its speed";
    const double floor_speed = boundary.velocity.x;
    const double v = spheres.attribute("velocity").at<Float3>(0).x;
    const double relative = v - floor_speed;
    const double spin = -spheres.attribute("angular_velocity").at<Float3>(0).z *
                        double(spheres.attribute("radius").at<float>(0));
    EXPECT_NEAR(relative / (5.0 / 7.0 * o.speed), 1, 3e-5);
    EXPECT_NEAR(v / (-2.0 / 7.0 * o.speed), 1, 1e-4);  // 3e-5 of 5/7 is 7.5e-5 of 2/7
    EXPECT_NEAR(spin / relative, 1, 1e-6);
    // The floor travelled 1000 steps at v0, to the compensated offset's precision.
    const double travelled = double(boundary.offset.x) + double(boundary.offset_low.x);
    const double dt = set.parameters().as<float>("dt");
    EXPECT_NEAR(travelled / (-1000.0 * dt * v0), 1, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Programs, ConveyorFloor, kCases, case_name);

class RisingFloor : public ::testing::TestWithParam<Case> {};

TEST_P(RisingFloor, LiftsTheSphereOnItByTheOffset) {
    // The floor pulled 0.1 m up by a spring of tau = 50 ms. Its largest deceleration,
    // e^-2 T / tau^2 = 5.4 m/s^2 at t = 2 tau, stays below g, so the sphere is carried, never
    // thrown. After 20 tau the spring is within (1 + 20) e^-20 T = 4e-9 m of the target and the
    // normal oscillation (ζ = 0.3) has died out, so the sphere rests at its old height + the
    // offset. Tolerance 1e-6 m: hi + lo positions are exact to ~1e-10 m even at 1000 m; what
    // remains is the damped oscillation's last wiggle (< 1e-7 m).
    scenarios::SlidingOptions o;
    o.offset = GetParam().offset;
    o.speed = 0;
    DataSet scene = scenarios::sliding_sphere(o);
    const double y0 = centre(scene.group(kSpheres), 0)[1];
    scene.parameters().set("boundary_target", Float3{0, 0.1f, 0});
    scene.parameters().set("boundary_response_time", 0.05f);
    const double dt = scene.parameters().as<float>("dt");
    auto simulator = simulate(std::move(scene), GetParam().program);
    const auto steps = static_cast<std::uint64_t>(std::ceil(1.0 / dt));
    simulator->run_iterations(steps);
    simulator->copy_to_host();
    const auto& set = simulator->data_sets().active();
    const auto boundary = read_moving_boundary(set.parameters());
    const double lifted = double(boundary.offset.y) + double(boundary.offset_low.y);
    EXPECT_NEAR(lifted, double(0.1f), 1e-8);
    EXPECT_NEAR(centre(set.group(kSpheres), 0)[1] - y0, lifted, 1e-6);
    EXPECT_EQ(simulator->spheres_outside_domain(), 0u) << "the domain moved with the walls";
}

// The thesis program far from the origin only (5000 steps each; the fast program gives its bits).
INSTANTIATE_TEST_SUITE_P(Programs, RisingFloor,
                         ::testing::Values(Case{"thesis", {0, 1000, 0}}, Case{"fast", {0, 0, 0}},
                                           Case{"fast", {0, 1000, 0}}),
                         case_name);

TEST(DemMovingBoundary, EveryProgramAdvancesTheSpringOncePerStep) {
    for (const char* program : {"thesis", "fused", "fast"}) {
        SCOPED_TRACE(program);
        scenarios::SceneOptions options;
        options.count = 200;
        DataSet scene = scenarios::moving_walls_scene(options);
        MovingBoundary expected = read_moving_boundary(scene.parameters());
        const BoundarySpring spring = read_boundary_spring(scene.parameters());
        const float dt = scene.parameters().as<float>("dt");
        for (int i = 0; i < 37; ++i)
            advance(expected, spring, dt);
        auto simulator = simulate(std::move(scene), program);
        simulator->run_iterations(37);
        simulator->copy_to_host();
        const auto actual = read_moving_boundary(simulator->data_sets().active().parameters());
        EXPECT_EQ(actual.offset, expected.offset);
        EXPECT_EQ(actual.offset_low, expected.offset_low);
        EXPECT_EQ(actual.velocity, expected.velocity);
        EXPECT_NE(expected.offset, Float3{}) << "the scene's boundary must move";
    }
}

TEST(DemMovingBoundary, ItsContactsChangeTheSpheres) {
    // The moving-walls scene against the same scene with the walls at rest: a boundary that the
    // kernels ignored would leave every sphere's force as at rest.
    scenarios::SceneOptions options;
    options.count = 200;
    auto moving = simulate(scenarios::moving_walls_scene(options), "fast");
    auto still = simulate(scenarios::wall_contact_scene(options), "fast");
    moving->run_iterations(20);
    still->run_iterations(20);
    moving->copy_to_host();
    still->copy_to_host();
    const auto& a = moving->data_sets().active().group(kSpheres).attribute("force");
    const auto& b = still->data_sets().active().group(kSpheres).attribute("force");
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        differing += a.at<Float3>(i) == b.at<Float3>(i) ? 0 : 1;
    EXPECT_GT(differing, a.size() / 10) << "the floor holds every sphere";
}

TEST(DemMovingBoundary, ARestartMidMotionRepeatsTheRunBitForBit) {
    for (const char* program : {"thesis", "fast"}) {
        SCOPED_TRACE(program);
        scenarios::SceneOptions options;
        options.count = 200;
        const DataSet scene = scenarios::moving_walls_scene(options);
        auto whole = simulate(scene.deep_copy(scene.name()), program);
        whole->run_iterations(60);
        whole->copy_to_host();

        auto first = simulate(scene.deep_copy(scene.name()), program);
        first->run_iterations(25);
        first->copy_to_host();
        output::Checkpoint checkpoint = output::deserialize_checkpoint(
            output::serialize_checkpoint(first->data_sets(), {}), "mid-motion checkpoint");
        auto second = simulate(std::move(checkpoint.data_sets), program, false);
        second->run_iterations(35);
        second->copy_to_host();

        const auto& expected = whole->data_sets().active();
        const auto& actual = second->data_sets().active();
        for (const char* name :
             {"position", "position_low", "velocity", "angular_velocity", "force", "torque"}) {
            const auto& x = expected.group(kSpheres).attribute(name);
            const auto& y = actual.group(kSpheres).attribute(name);
            ASSERT_EQ(x.byte_size(), y.byte_size());
            EXPECT_EQ(std::memcmp(x.bytes(), y.bytes(), x.byte_size()), 0) << name;
        }
        const auto boundary_x = read_moving_boundary(expected.parameters()),
                   boundary_y = read_moving_boundary(actual.parameters());
        EXPECT_EQ(boundary_x.offset, boundary_y.offset);
        EXPECT_EQ(boundary_x.offset_low, boundary_y.offset_low);
        EXPECT_EQ(boundary_x.velocity, boundary_y.velocity);
    }
}

}  // namespace
}  // namespace viper::dem
