// Specification: the two steering forces of thesis §6.4 on an SPH fluid, in both programs.
//   - external_force ("push") adds a force in newtons to every particle: particles in free flight
//     follow x0 + v0 t + (F/m) t²/2;
//   - the moving boundary (particle/moving_boundary.hpp) displaces the tank's walls: its spring
//     follows the critically damped step response, a fluid in a tank moving at constant speed
//     stays inside it and moves with it, the state is in the parameters after copy_to_host, and
//     a restart from a checkpoint taken mid-motion continues bit for bit (readable program);
//   - parameters that are not finite are refused, naming the data set and the parameter.
// The comparisons with the CPU reference are in sph_simulator_test.cpp (readable program) and
// sph_fast_step_test.cpp (fast program), next to those without the push and the moving tank.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/sph/sph_reference.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "support/test_context.hpp"

namespace viper::sph {
namespace {

constexpr double kUnitRoundoff = 0x1p-24;  // float: |fl(x) − x| <= 2^-24 |x|
constexpr const char* kPrograms[] = {"readable", "fast"};

SphOptions program(const char* name) {
    SphOptions options;
    options.program = name;
    return options;
}

Double3 centre(const DataSet& set, std::size_t i) {
    return dem::centre(set.group(kFluid), i);
}

// ---- external force -------------------------------------------------------------------------

// Eight particles 0.1 m apart (h = 0.019 m: none is another's neighbour) and at least 0.3 m from
// every wall (the walls act within d_w = 0.005 m, their mirror images within h/2), no gravity:
// the external force is the only force, so each particle flies on its own parabola.
struct FreeFlight {
    DataSets sets;
    float mass = 0;
    Float3 force{};
    std::vector<Double3> x0, v0;
};

FreeFlight free_flight() {
    FreeFlight flight;
    auto& set = flight.sets.add("free flight");
    auto fluid = fluid_for_spacing(0.01, 10.0);
    fluid.gravity = {0, 0, 0};
    fluid.domain_min = {0, 0, 0};
    fluid.domain_max = {1, 1, 1};
    fluid.dt = 1e-4;
    const float m = static_cast<float>(fluid.particle_mass);
    // F = m (5, −3, 2) m/s²: a push of a few g, in newtons.
    flight.force = Float3{5 * m, -3 * m, 2 * m};
    fluid.external_force = {flight.force.x, flight.force.y, flight.force.z};
    make_sph_data_set(set, fluid);
    flight.mass = set.parameters().as<float>("particle_mass");
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const Double3 x{0.4 + 0.1 * i, 0.4 + 0.1 * j, 0.4 + 0.1 * k};
                const Double3 v{0.5 - 0.4 * i, -0.25 + 0.5 * j, 0.125 * k};
                add_particle(set, x, v);
                flight.x0.push_back(x);
                flight.v0.push_back({float(v[0]), float(v[1]), float(v[2])});  // stored as float
            }
    set.capture_initial();
    return flight;
}

// Velocity Verlet is exact for a constant force (its position update is the Taylor polynomial
// of degree 2, and F does not change), so only float rounding separates the device from the
// parabola. Per step: each of the two kicks rounds the sum v + (dt/2 /m) F, at most
// 2^-24 |v|max, so after n steps |Δv| <= 2n 2^-24 |v|max, plus the kick's factor, rounded three
// times (dt/2, /m, ×F) but the same every step, 3·2^-24 |a| t; the drift is compensated (TwoSum),
// so x only collects dt·Δv: |Δx(N)| <= Σ_n dt 2n 2^-24 |v|max + 3·2^-24 |a| t²/2
// ≈ 2^-24 (N² dt |v|max + 1.5 |a| t²). The test allows twice that: 1.5e-5 m for the 1000 steps
// here, against a push of |a| t²/2 = 0.03 m (a force off by any factor, applied in one kick
// only, or divided by m twice fails by far more).
TEST(SphPush, ParticlesInFreeFlightFollowTheParabolaOfTheForce) {
    constexpr int kSteps = 1000;
    for (const char* name : kPrograms) {
        SCOPED_TRACE(name);
        auto flight = free_flight();
        const double dt = flight.sets.active().parameters().as<float>("dt");
        const double t = kSteps * dt;
        const std::array<double, 3> a = {double(flight.force.x) / flight.mass,
                                         double(flight.force.y) / flight.mass,
                                         double(flight.force.z) / flight.mass};
        const double a_norm = std::hypot(a[0], a[1], a[2]);
        double v_max = 0;
        for (const auto& v : flight.v0)
            v_max = std::max(v_max, std::hypot(v[0], v[1], v[2]) + a_norm * t);
        const double position_bound =
            2 * kUnitRoundoff * (double(kSteps) * kSteps * dt * v_max + 1.5 * a_norm * t * t);
        const double velocity_bound = 2 * kUnitRoundoff * (2.0 * kSteps * v_max + 3 * a_norm * t);

        auto reference = SphReference<double>::from(flight.sets.active());
        reference.evaluate_forces();
        SphSimulator simulator(testing::test_context(), std::move(flight.sets), program(name));
        simulator.run_iterations(kSteps);
        for (int s = 0; s < kSteps; ++s)
            reference.step();
        simulator.copy_to_host();
        const auto& set = simulator.data_sets().active();
        const auto& velocity = set.group(kFluid).attribute("velocity");
        for (std::size_t i = 0; i < flight.x0.size(); ++i) {
            SCOPED_TRACE("particle " + std::to_string(i));
            const auto x = centre(set, i);
            const auto v = velocity.at<Float3>(i);
            const double vs[3] = {v.x, v.y, v.z};
            for (int c = 0; c < 3; ++c) {
                const double expected_x =
                    flight.x0[i][c] + flight.v0[i][c] * t + 0.5 * a[c] * t * t;
                const double expected_v = flight.v0[i][c] + a[c] * t;
                EXPECT_NEAR(x[c], expected_x, position_bound) << "axis " << c;
                EXPECT_NEAR(vs[c], expected_v, velocity_bound) << "axis " << c;
                // The double reference: the same parabola to double rounding.
                EXPECT_NEAR(reference.centres()[i][c], expected_x, 1e-12) << "axis " << c;
            }
        }
        EXPECT_EQ(simulator.diagnostics().particles_outside, 0u);
    }
}

TEST(SphPush, IsAParameterOfEveryDataSetAndZeroByDefault) {
    DataSet set("plain");
    make_sph_data_set(set, fluid_for_spacing(0.01, 10.0));
    EXPECT_EQ(set.parameters().as<Float3>("external_force"), (Float3{0, 0, 0}));
    const auto device = device_parameters(fluid_parameters(set), 0);
    for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(device.external_force.s[c], 0.f);
        EXPECT_EQ(device.boundary_velocity.s[c], 0.f);
    }
    auto fluid = fluid_for_spacing(0.01, 10.0);
    fluid.external_force = {0, std::numeric_limits<double>::infinity(), 0};
    DataSet broken("broken");
    try {
        make_sph_data_set(broken, fluid);
        ADD_FAILURE() << "a non-finite push was accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("SPH parameter 'external_force' must be finite"),
                  std::string::npos)
            << error.what();
    }
}

// ---- moving boundary --------------------------------------------------------------------------

// The free-flight particles in the middle of their 1 m tank: the boundary can move by centimetres
// without meeting them.
DataSets still_particles() {
    auto flight = free_flight();
    flight.sets.active().parameters().set("external_force", Float3{});
    for (std::size_t i = 0; i < flight.x0.size(); ++i)
        flight.sets.active().group(kFluid).attribute("velocity").set(i, Float3{});
    flight.sets.active().capture_initial();
    return std::move(flight.sets);
}

Double3 offset_of(const Parameters& parameters) {
    const auto high = parameters.as<Float3>("boundary_offset");
    const auto low = parameters.as<Float3>("boundary_offset_low");
    return {double(high.x) + low.x, double(high.y) + low.y, double(high.z) + low.z};
}

// A step of the target (a "move boundary" command) through the simulator: after every 100 steps
// the offset in the parameters (copy_to_host writes it there) follows the critically damped
// response x(t) = T (1 − (1 + w t) e^{−w t}), w = 1/τ. Semi-implicit Euler is first order; its
// recurrence for this system, evaluated in double for w dt from 0.02 to 0.5, stays within
// 0.31–0.35 w dt |T| of the analytic response at every step (its global error, largest near
// t = 1/w), so the bound is 0.5 w dt |T| per component (here w dt = 5e-3: 1.25e-4 m of 0.05 m),
// plus float rounding of the velocity (2^-24 |v| per step, ~1e-9 m over the run). The same
// recurrence in double is followed to 1e-6 |T|: the simulator advances once per step, by dt.
TEST(SphMovingBoundary, TheSpringFollowsTheCriticallyDampedStepResponse) {
    const std::array<double, 3> target = {0.05, -0.02, 0.03};
    const double tau = 0.02;
    for (const char* name : kPrograms) {
        SCOPED_TRACE(name);
        SphSimulator simulator(testing::test_context(), still_particles(), program(name));
        simulator.submit(commands::SetParameter{"boundary_response_time", Value{float(tau)}});
        simulator.submit(commands::SetParameter{
            "boundary_target",
            Value{Float3{float(target[0]), float(target[1]), float(target[2])}}});
        const double dt = simulator.data_sets().active().parameters().as<float>("dt");
        const double w = 1 / double(float(tau));
        std::array<double, 3> x{}, v{};  // the recurrence, in double
        for (int block = 1; block <= 20; ++block) {
            simulator.run_iterations(100);
            for (int s = 0; s < 100; ++s)
                for (int c = 0; c < 3; ++c) {
                    v[c] += dt * (w * w * (float(target[c]) - x[c]) - 2 * w * v[c]);
                    x[c] += dt * v[c];
                }
            simulator.copy_to_host();
            const auto offset = offset_of(simulator.data_sets().active().parameters());
            const double t = 100.0 * block * dt;
            for (int c = 0; c < 3; ++c) {
                const double T = float(target[c]);
                const double analytic = T * (1 - (1 + w * t) * std::exp(-w * t));
                EXPECT_NEAR(offset[c], analytic, 0.5 * w * dt * std::abs(T) + 1e-7)
                    << "axis " << c << ", t = " << t;
                EXPECT_NEAR(offset[c], x[c], 1e-6 * std::abs(T)) << "axis " << c << ", t = " << t;
                EXPECT_LE(offset[c] / T, 1.0) << "axis " << c << ", t = " << t;  // no overshoot
            }
        }
        // After 10 τ the response is within 11 e^-10 = 5e-4 of the target (and never beyond it).
        const auto offset = offset_of(simulator.data_sets().active().parameters());
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(offset[c], target[c], 6e-4 * std::abs(target[c])) << "axis " << c;
        EXPECT_EQ(simulator.moving_boundary().offset,
                  simulator.data_sets().active().parameters().as<Float3>("boundary_offset"));
    }
}

// A settled layer of water (12 × 4 × 6 particles filling the floor of a 6 × 10 × 3 cm tank)
// carried along x at V = 0.5 m/s: the tank's velocity is set, its target is far ahead and its
// speed limit is V, so it moves at exactly V; the fluid starts with V too. In the tank's frame
// this is a layer at rest under gravity, so in 2000 steps (0.08 s, the tank moving by 4 cm, two
// thirds of its length) no particle leaves the moving tank and the fluid moves with it: the
// model is Galilean invariant (pair forces depend on differences of positions and velocities,
// the walls on positions relative to the tank and v − V), so only float rounding (~1e-7
// relative per term) and the layer's vertical settling, symmetric in x, change Σ m v_x. Walls
// that stayed behind would hold the fluid (it would reach the far wall after 0.12 s, and its
// dashpot, c_w = 8000/s, damps v_x at the faces at once); a dashpot on v instead of v − V would
// brake the particles at the front face by c_w V per unit mass. The bound 1e-3 V is far below
// either; measured: 5e-5 V (readable) and 1.5e-4 V (fast: its pair distances drop the low parts
// of the centres, up to ulp(x)/2, which grows as the tank travels), mean displacement within
// 2e-6 V t of V t.
TEST(SphMovingBoundary, AFluidInATankMovingAtConstantSpeedMovesWithIt) {
    constexpr int kSteps = 2000;
    const float speed = 0.5f;
    for (const char* name : kPrograms) {
        SCOPED_TRACE(name);
        DataSets sets;
        auto& set = sets.add("carried layer");
        const double s = 0.005;
        auto fluid = fluid_for_spacing(s, 20.0);
        fluid.domain_min = {0, 0, 0};
        fluid.domain_max = {0.06, 0.1, 0.03};
        make_sph_data_set(set, fluid);
        add_lattice_block(set, {0, 0, 0}, {0.06, 0.02, 0.03}, s, {speed, 0, 0});
        auto& p = set.parameters();
        p.set("boundary_velocity", Float3{speed, 0, 0});
        p.set("boundary_target", Float3{1000, 0, 0});
        p.set("boundary_max_speed", speed);
        set.capture_initial();
        const std::size_t n = set.group(kFluid).size();
        ASSERT_EQ(n, 12u * 4u * 6u);
        double x_start = 0;
        for (std::size_t i = 0; i < n; ++i)
            x_start += centre(set, i)[0] / double(n);
        SphSimulator simulator(testing::test_context(), std::move(sets), program(name));
        simulator.run_iterations(kSteps);
        simulator.check_final_state();
        simulator.copy_to_host();
        const auto& after = simulator.data_sets().active();
        const double dt = after.parameters().as<float>("dt");
        const double t = kSteps * dt;
        const auto offset = offset_of(after.parameters());
        EXPECT_NEAR(offset[0], speed * t, 1e-6 * speed * t);
        EXPECT_EQ(offset[1], 0.0);
        EXPECT_EQ(offset[2], 0.0);
        EXPECT_EQ(after.parameters().as<Float3>("boundary_velocity"), (Float3{speed, 0, 0}));
        EXPECT_EQ(simulator.diagnostics().particles_outside, 0u);
        double mean_x = 0, mean_vx = 0, max_vy = 0;
        std::size_t outside = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const auto x = centre(after, i);
            const auto v = after.group(kFluid).attribute("velocity").at<Float3>(i);
            mean_x += x[0] / double(n);
            mean_vx += v.x / double(n);
            max_vy = std::max(max_vy, double(std::abs(v.y)));
            for (int c = 0; c < 3; ++c)
                outside += x[c] < fluid.domain_min[c] + offset[c] ||
                           x[c] > fluid.domain_max[c] + offset[c];
        }
        EXPECT_EQ(outside, 0u);
        EXPECT_NEAR(mean_vx, speed, 1e-3 * speed);
        EXPECT_NEAR(mean_x - x_start, speed * t, 1e-3 * speed * t);
        std::printf(
            "%s: mean v_x − V = %.3g V, mean displacement − V t = %.3g V t, max |v_y| %.3g\n", name,
            mean_vx / speed - 1, (mean_x - x_start) / (speed * t) - 1, max_vy);
    }
}

// The state of a run to compare bit for bit: every particle's position, position_low and
// velocity, and the boundary's parameters.
std::vector<Float3> state_of(const DataSet& set) {
    std::vector<Float3> state;
    const auto& fluid = set.group(kFluid);
    for (std::size_t i = 0; i < fluid.size(); ++i)
        for (const char* attribute : {"position", "position_low", "velocity", "force"})
            state.push_back(fluid.attribute(attribute).at<Float3>(i));
    for (const char* parameter : {"boundary_offset", "boundary_offset_low", "boundary_velocity"})
        state.push_back(set.parameters().as<Float3>(parameter));
    return state;
}

// The small dam break of sph_simulator_test.cpp in a tank pulled sideways by the spring (τ =
// 0.01 s toward 1 cm along x, so the walls are mid-motion at step 30 and hit the fluid) while a
// push of m · 3 m/s² acts along z.
DataSets pulled_dam_break() {
    DataSets sets;
    auto& set = sets.add("pulled dam break");
    DamBreakSpec spec;
    spec.column_width = 0.04;
    spec.tank_length = 0.12;
    spec.tank_height = 0.1;
    build_dam_break(set, spec);
    auto& p = set.parameters();
    p.set("boundary_target", Float3{0.01f, 0, 0});
    p.set("boundary_response_time", 0.01f);
    p.set("external_force", Float3{0, 0, 3 * p.as<float>("particle_mass")});
    set.capture_initial();
    return sets;
}

// A checkpoint written mid-motion (readable program: its sums follow the particle order, so a
// restart repeats them; docs/sph.md) and restored into a new simulator as `viper run --restart`
// does (no priming: the checkpoint holds the forces) continues bit for bit: 30 + 30 steps equal
// 60, the particles and the boundary's state.
TEST(SphMovingBoundary, ARestartFromACheckpointMidMotionContinuesBitForBit) {
    SphSimulator straight(testing::test_context(), pulled_dam_break(), program("readable"));
    straight.run_iterations(60);
    straight.copy_to_host();

    SphSimulator first(testing::test_context(), pulled_dam_break(), program("readable"));
    first.run_iterations(30);
    first.copy_to_host();
    const auto moving = first.data_sets().active().parameters().as<Float3>("boundary_velocity");
    ASSERT_GT(moving.x, 0.05f);  // mid-motion: the walls move at 5 cm/s or more
    const auto bytes = output::serialize_checkpoint(first.data_sets(), {30, first.time(), {}});
    auto checkpoint = output::deserialize_checkpoint(bytes, "mid-motion");
    SphOptions options = program("readable");
    options.prime_forces = false;
    SphSimulator resumed(testing::test_context(), std::move(checkpoint.data_sets), options);
    resumed.set_clock(checkpoint.meta.step, checkpoint.meta.time);
    resumed.run_iterations(30);
    resumed.copy_to_host();

    const auto a = state_of(straight.data_sets().active());
    const auto b = state_of(resumed.data_sets().active());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        ASSERT_TRUE(a[k].x == b[k].x && a[k].y == b[k].y && a[k].z == b[k].z) << "entry " << k;
    EXPECT_EQ(resumed.steps(), 60u);
}

// Parameters of the boundary that are not finite are refused by the validator of restored data
// sets (a checkpoint), naming the data set and the parameter.
TEST(SphMovingBoundary, TheValidatorRefusesABoundaryThatIsNotFinite) {
    DataSet set("tank");
    make_sph_data_set(set, fluid_for_spacing(0.01, 10.0));
    EXPECT_NO_THROW(validate_sph_data_set(set));
    set.parameters().set("boundary_offset", Float3{0, std::nanf(""), 0});
    try {
        validate_sph_data_set(set);
        ADD_FAILURE() << "a NaN offset was accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what())
                      .find("data set 'tank', parameters: SPH parameter 'boundary_offset' must "
                            "be finite"),
                  std::string::npos)
            << error.what();
    }
    set.parameters().set("boundary_offset", Float3{});
    set.parameters().set("boundary_response_time", 0.f);
    EXPECT_THROW(validate_sph_data_set(set), Error);
}

}  // namespace
}  // namespace viper::sph
