// Specification: the OpenCL SPH simulator (readable program, kernels/sph/sph.cl) computes the
// model of docs/sph.md: per attribute it agrees with the CPU reference (sph_reference.hpp) after
// 1, 10 and 100 steps, for both equations of state, with and without surface tension; it repeats
// itself bit for bit; it names the particle that goes non-finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/sph/sph_reference.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "support/test_context.hpp"

namespace viper::sph {
namespace {

// A small dam break: 8 × 16 × 6 = 768 particles, the column collapsing against the walls — every
// force term is active (pressure, viscosity, walls on five faces, gravity). `pulled`: the steering
// forces of thesis §6.4 act too — the tank is pulled 1 cm along x by the moving boundary's spring
// (τ = 0.01 s, so its walls reach 0.37 m/s and push the column) and a push of m · 3 m/s² acts
// along z (into the back wall).
DataSets small_dam_break(EquationOfState eos, double surface_tension = 0, double agitation = 0,
                         bool pulled = false) {
    DataSets sets;
    auto& set = sets.add("small dam break");
    DamBreakSpec spec;
    spec.column_width = 0.04;
    spec.tank_length = 0.12;
    spec.tank_height = 0.1;
    spec.equation_of_state = eos;
    build_dam_break(set, spec);
    set.parameters().set("surface_tension", static_cast<float>(surface_tension));
    if (pulled) {
        auto& p = set.parameters();
        p.set("boundary_target", Float3{0.01f, 0, 0});
        p.set("boundary_response_time", 0.01f);
        p.set("external_force", Float3{0, 0, 3 * p.as<float>("particle_mass")});
    }
    // Random velocities up to `agitation` per component, so viscosity acts from the first step.
    std::mt19937 random(7);
    std::uniform_real_distribution<float> component(-1.f, 1.f);
    auto& velocity = set.group(kFluid).attribute("velocity");
    for (std::size_t i = 0; agitation > 0 && i < velocity.size(); ++i)
        velocity.set(
            i, Float3{float(agitation) * component(random), float(agitation) * component(random),
                      float(agitation) * component(random)});
    set.capture_initial();
    return sets;
}

struct Deviation {
    double position = 0;  // max |Δx| / s
    double velocity = 0;  // max |Δv| / max |v_ref|
    double density = 0;   // max |Δρ| / ρ0
    double force = 0;     // max |ΔF| / max |F_ref|
};

template <class Real>
Deviation compare(const DataSet& set, const SphReference<Real>& reference, double spacing) {
    const auto& fluid = set.group(kFluid);
    Deviation d;
    double max_v = 1e-30, max_f = 1e-30;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const auto v = reference.velocities()[i];
        const auto f = reference.forces()[i];
        max_v = std::max(max_v, std::hypot(double(v[0]), double(v[1]), double(v[2])));
        max_f = std::max(max_f, std::hypot(double(f[0]), double(f[1]), double(f[2])));
    }
    const double rho0 = reference.fluid().rest_density;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const auto x = dem::centre(fluid, i);
        const auto& xr = reference.centres()[i];
        d.position =
            std::max(d.position, std::hypot(x[0] - xr[0], x[1] - xr[1], x[2] - xr[2]) / spacing);
        const auto v = fluid.attribute("velocity").at<Float3>(i);
        const auto& vr = reference.velocities()[i];
        d.velocity = std::max(
            d.velocity,
            std::hypot(v.x - double(vr[0]), v.y - double(vr[1]), v.z - double(vr[2])) / max_v);
        const auto f = fluid.attribute("force").at<Float3>(i);
        const auto& fr = reference.forces()[i];
        d.force = std::max(
            d.force,
            std::hypot(f.x - double(fr[0]), f.y - double(fr[1]), f.z - double(fr[2])) / max_f);
        d.density = std::max(d.density, std::abs(fluid.attribute("density").at<float>(i) -
                                                 double(reference.densities()[i])) /
                                            rho0);
    }
    return d;
}

struct Case {
    EquationOfState eos;
    double surface_tension;
    double agitation;
    const char* name;
    bool pulled = false;  // the moving tank and the push (small_dam_break)
};

class KernelAgainstReference : public ::testing::TestWithParam<Case> {};

// Tolerances, as fractions of s (positions), of ρ0 (density) and of the largest |v| and |F|
// (velocity, force). The float reference does the device's float operations in the same order;
// only the positions (compensated pairs vs double, ~1e-7 s apart) and PoCL's pow/sqrt (a few ulp)
// differ, so after one step it agrees to ~1e-7 (measured: bit for bit without agitation). The
// double reference differs by float rounding: the pressure sums cancel (|ΣF| ≪ Σ|F| in a fluid at
// rest), which amplifies the 1e-7 rounding of single terms to ~3e-4 of the largest force (measured
// 3.0e-4). Differences then grow with the flow's sensitivity (acoustic waves cross the column
// ~3 times in 100 steps, and the walls' mirror terms add the particles' wall distances to that);
// the bounds are ≥ 3× the largest of the measured values (5 cases × 2 references; after 10
// steps: force 6.5e-3, velocity 4.0e-4; after 100: density 5.5e-5, force 8.4e-3, velocity
// 6.0e-3, position 5.1e-5, the largest in the agitated case against double), while a wrong term
// (sign, factor 2, a missing m/ρ) changes forces by O(1) at once. Surface tension switches on where
// |n| ≥ l, a discontinuity: a particle at the threshold may flip between float and double, so the
// double comparison after 100 steps skips those cases. The pulled cases hold the same bounds
// (measured after 100 steps: density 2.3e-6, velocity 1.6e-4, position 8.5e-6) except for the
// force after 100 steps: a wall's dashpot switches on where a particle enters the walls' range
// d_w, a jump of c_w |v − V| per unit mass, and the pulled walls approach the fluid at ~0.3 m/s
// (8000/s × 0.3 m/s, ten times the largest other force), so a particle at the edge of the range
// may flip between the device and either reference (measured: 5.4e-2 of the largest |F| at one
// particle, 3e-9 m inside the range of the moving wall); their forces after 1 and 10 steps are
// held.
struct Bounds {
    int steps;
    double density, force, velocity, position;
};
constexpr Bounds kBounds[] = {
    {1, 2e-6, 3e-3, 3e-3, 1e-7},
    {10, 3e-6, 2e-2, 3e-3, 3e-6},
    {100, 5e-4, 3e-2, 2e-2, 2e-3},
};

TEST_P(KernelAgainstReference, AfterOneTenAndHundredSteps) {
    const auto& c = GetParam();
    auto sets = small_dam_break(c.eos, c.surface_tension, c.agitation, c.pulled);
    auto reference_float = SphReference<float>::from(sets.active());
    auto reference_double = SphReference<double>::from(sets.active());
    reference_float.evaluate_forces();
    reference_double.evaluate_forces();
    SphSimulator simulator(testing::test_context(), std::move(sets));
    const double spacing = 0.005;
    int done = 0;
    for (const auto& bound : kBounds) {
        simulator.run_iterations(static_cast<std::uint64_t>(bound.steps - done));
        for (; done < bound.steps; ++done) {
            reference_float.step();
            reference_double.step();
        }
        simulator.copy_to_host();
        const auto& set = simulator.data_sets().active();
        const bool skip_double = bound.steps == 100 && c.surface_tension > 0;
        for (const auto& [d, which] :
             {std::pair{compare(set, reference_float, spacing), "float"},
              std::pair{compare(set, reference_double, spacing), "double"}}) {
            if (skip_double && std::string(which) == "double")
                continue;
            SCOPED_TRACE(std::string(c.name) + ", " + which + " reference, after " +
                         std::to_string(bound.steps) + " steps");
            EXPECT_LT(d.density, bound.density);
            if (!(c.pulled && bound.steps == 100)) {
                EXPECT_LT(d.force, bound.force);
            }
            EXPECT_LT(d.velocity, bound.velocity);
            EXPECT_LT(d.position, bound.position);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Sph, KernelAgainstReference,
    ::testing::Values(Case{EquationOfState::Tait, 0, 0, "tait"},
                      Case{EquationOfState::IdealGas, 0, 0, "ideal_gas"},
                      Case{EquationOfState::Tait, 0.0728, 0, "tait_surface_tension"},
                      Case{EquationOfState::Tait, 0, 0.1, "tait_agitated"},
                      Case{EquationOfState::IdealGas, 0.0728, 0.1, "ideal_gas_agitated_surface"},
                      Case{EquationOfState::Tait, 0, 0, "tait_pulled_and_pushed", true},
                      Case{EquationOfState::Tait, 0, 0.1, "tait_agitated_pulled_and_pushed", true}),
    [](const auto& test) { return std::string(test.param.name); });

TEST(SphSimulator, RepeatsItselfBitForBit) {
    auto run = [] {
        SphSimulator simulator(testing::test_context(), small_dam_break(EquationOfState::Tait));
        simulator.run_iterations(50);
        simulator.copy_to_host();
        const auto& fluid = simulator.data_sets().active().group(kFluid);
        std::vector<Float3> state;
        for (std::size_t i = 0; i < fluid.size(); ++i) {
            state.push_back(fluid.attribute("position").at<Float3>(i));
            state.push_back(fluid.attribute("velocity").at<Float3>(i));
        }
        return state;
    };
    const auto a = run();
    const auto b = run();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        ASSERT_TRUE(a[k].x == b[k].x && a[k].y == b[k].y && a[k].z == b[k].z) << "entry " << k;
}

TEST(SphSimulator, ReportsTheTimeStepLimitsItMeasured) {
    SphSimulator simulator(testing::test_context(), small_dam_break(EquationOfState::Tait));
    simulator.run_iterations(100);
    const auto& d = simulator.diagnostics();
    EXPECT_EQ(d.checks, 10u);            // every 10 steps
    EXPECT_GT(d.max_speed, 0.05);        // falling for 100 steps of 4e-5 s·g... and spreading
    EXPECT_EQ(d.checks_over_limit, 0u);  // the generator's dt respects every limit
    EXPECT_GT(d.last_limits.smallest(), 0.0);
    EXPECT_EQ(d.particles_outside, 0u);
}

TEST(SphSimulator, NamesTheParticleThatGoesNonFinite) {
    auto sets = small_dam_break(EquationOfState::Tait);
    // dt 1000× too large: the column explodes within a few steps.
    sets.active().parameters().set("dt", 0.04f);
    SphSimulator simulator(testing::test_context(), std::move(sets));
    try {
        simulator.run_iterations(200);
        FAIL() << "expected a failure";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("particle "), std::string::npos) << message;
        EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
        EXPECT_NE(message.find("time step"), std::string::npos) << message;
    }
}

// Steering the smoothing length (a SetParameter command) re-sizes the neighbour search: the
// state afterwards equals a fresh simulator's with that h, bit for bit.
TEST(SphSimulator, ASteeredSmoothingLengthReachesTheNeighbourSearch) {
    const float larger_h = 1.2f * 0.0095f;
    SphSimulator steered(testing::test_context(), small_dam_break(EquationOfState::Tait));
    steered.submit(commands::SetParameter{"smoothing_length", Value{larger_h}});
    steered.run_iterations(20);
    steered.copy_to_host();

    auto sets = small_dam_break(EquationOfState::Tait);
    sets.active().parameters().set("smoothing_length", Value{larger_h});
    auto& radius = sets.active().group(kFluid).attribute("radius");
    for (std::size_t i = 0; i < radius.size(); ++i)
        radius.set(i, 0.5f * larger_h);
    SphSimulator fresh(testing::test_context(), std::move(sets));
    fresh.run_iterations(20);
    fresh.copy_to_host();
    const auto& a = steered.data_sets().active().group(kFluid);
    const auto& b = fresh.data_sets().active().group(kFluid);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto x = a.attribute("position").at<Float3>(i);
        const auto y = b.attribute("position").at<Float3>(i);
        ASSERT_TRUE(x.x == y.x && x.y == y.y && x.z == y.z) << "particle " << i;
        ASSERT_EQ(a.attribute("density").at<float>(i), b.attribute("density").at<float>(i));
    }
}

SphOptions program(const char* name) {
    SphOptions options;
    options.program = name;
    return options;
}

// The fast program (sph_fast_step.hpp) computes the same physics as the readable one, summed
// in cell order: after 100 steps of the agitated dam break they agree within the bounds above
// for 100 steps against the float reference (the fast step's own test, sph_fast_step_test.cpp,
// holds it to the reference per attribute) — also in the pulled tank with the push, where both
// programs move the walls by the same host arithmetic (the same bits of the boundary's state).
TEST(SphSimulator, FastProgramFollowsTheReadableOne) {
    for (const bool pulled : {false, true}) {
        SCOPED_TRACE(pulled ? "pulled and pushed" : "plain");
        const auto run = [pulled](const char* name) {
            SphSimulator simulator(testing::test_context(),
                                   small_dam_break(EquationOfState::Tait, 0, 0.1, pulled),
                                   program(name));
            simulator.run_iterations(100);
            simulator.copy_to_host();
            return std::pair{SphReference<double>::from(simulator.data_sets().active()),
                             simulator.diagnostics()};
        };
        const auto [readable, readable_checks] = run("readable");
        SphSimulator fast(testing::test_context(),
                          small_dam_break(EquationOfState::Tait, 0, 0.1, pulled), program("fast"));
        fast.run_iterations(100);
        fast.copy_to_host();
        const auto d = compare(fast.data_sets().active(), readable, 0.005);
        const auto& bound = kBounds[2];
        EXPECT_LT(d.density, bound.density);
        EXPECT_LT(d.force, bound.force);
        EXPECT_LT(d.velocity, bound.velocity);
        EXPECT_LT(d.position, bound.position);
        // The check step runs on the fast program's state too.
        EXPECT_EQ(fast.diagnostics().checks, readable_checks.checks);
        EXPECT_NEAR(fast.diagnostics().max_speed, readable_checks.max_speed,
                    0.01 * readable_checks.max_speed);
        EXPECT_EQ(fast.steps(), 100u);
        const auto& boundary = fast.moving_boundary();
        const auto& readable_boundary = readable.boundary();
        EXPECT_EQ(boundary.offset, readable_boundary.offset);
        EXPECT_EQ(boundary.offset_low, readable_boundary.offset_low);
        EXPECT_EQ(boundary.velocity, readable_boundary.velocity);
        if (pulled) {
            EXPECT_GT(boundary.offset.x, 1e-3f);  // the walls moved: 2.7 mm in 100 steps
        }
    }
}

// Programs switch between runs and commands act on the state in between: readable, fast and
// readable again with a velocity command before the fast part equals the same sequence run on
// the readable program alone, within the fast program's rounding.
TEST(SphSimulator, ProgramsSwitchAndCommandsActOnTheFastState) {
    SphSimulator switching(testing::test_context(), small_dam_break(EquationOfState::Tait),
                           program("readable"));
    SphSimulator readable(testing::test_context(), small_dam_break(EquationOfState::Tait),
                          program("readable"));
    for (auto* simulator : {&switching, &readable}) {
        simulator->run_iterations(30);
        simulator->submit(
            commands::ModifyAttribute{kFluid, "velocity.x", Op::Add, Value{0.2f}, {}});
    }
    switching.submit(commands::ProgramSequence{SphSimulator::fast_program()});
    switching.run_iterations(30);
    readable.run_iterations(30);
    switching.submit(commands::ProgramSequence{SphSimulator::readable_program()});
    switching.run_iterations(30);
    readable.run_iterations(30);
    switching.copy_to_host();
    readable.copy_to_host();
    const auto reference = SphReference<double>::from(readable.data_sets().active());
    const auto d = compare(switching.data_sets().active(), reference, 0.005);
    EXPECT_LT(d.position, kBounds[2].position);
    EXPECT_LT(d.velocity, kBounds[2].velocity);
    EXPECT_LT(d.density, kBounds[2].density);
    // The command's push is there: the mean x velocity is well above what the collapse gives.
    double mean_vx = 0;
    const auto& fluid = switching.data_sets().active().group(kFluid);
    for (std::size_t i = 0; i < fluid.size(); ++i)
        mean_vx += fluid.attribute("velocity").at<Float3>(i).x / double(fluid.size());
    EXPECT_GT(mean_vx, 0.1);
    EXPECT_EQ(switching.steps(), 90u);
    EXPECT_TRUE(switching.command_errors().empty());
}

TEST(SphSimulator, FastProgramNamesTheParticleThatGoesNonFinite) {
    auto sets = small_dam_break(EquationOfState::Tait);
    sets.active().parameters().set("dt", 0.04f);
    SphSimulator simulator(testing::test_context(), std::move(sets), program("fast"));
    try {
        simulator.run_iterations(200);
        FAIL() << "expected a failure";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("non-finite"), std::string::npos) << error.what();
    }
}

// The guard runs at every step, not only at the measuring checks (every 10 steps): a velocity
// made non-finite after step 3 stops the run at step 4 in both programs, naming the particle,
// before anything (frame, checkpoint) could be written from that state. Particle 0: the NaN
// reaches its neighbours through viscosity within the step, and 0 is still the lowest id.
TEST(SphSimulator, NonFiniteStateStopsTheNextStepInEitherProgram) {
    for (const char* name : {"readable", "fast"}) {
        SphSimulator simulator(testing::test_context(), small_dam_break(EquationOfState::Tait),
                               program(name));
        simulator.run_iterations(3);
        simulator.submit(
            commands::SetAttributeElement{kFluid, "velocity", 0, Float3{std::nanf(""), 0, 0}});
        try {
            simulator.run_iterations(5);
            ADD_FAILURE() << name << ": expected a failure";
        } catch (const Error& error) {
            EXPECT_NE(std::string(error.what())
                          .find("particle 0 of group 'fluid' has a non-finite "
                                "position, velocity or force after step 4"),
                      std::string::npos)
                << name << ": " << error.what();
        }
        EXPECT_EQ(simulator.steps(), 4u) << name;
    }
}

// A dt above the measured limits that has not (yet) blown up is reported as a failed check,
// with the figures, for `viper run` to exit non-zero on; within the limits nothing is.
TEST(SphSimulator, ChecksOverTheLimitAreReportedAsFailedChecks) {
    SphSimulator within(testing::test_context(), small_dam_break(EquationOfState::Tait));
    within.run_iterations(10);
    ASSERT_EQ(within.diagnostics().checks, 1u);
    EXPECT_EQ(within.failed_checks(), "");
    const double limit = within.diagnostics().last_limits.smallest();

    auto sets = small_dam_break(EquationOfState::Tait);
    sets.active().parameters().set("dt", static_cast<float>(3 * limit));
    SphSimulator over(testing::test_context(), std::move(sets));
    over.run_iterations(10);  // 10 steps at 3x the limit: still finite, but not to be trusted
    ASSERT_EQ(over.diagnostics().checks_over_limit, 1u);
    EXPECT_NE(over.failed_checks().find("SPH: 1 of 1 checks found the time step dt = "),
              std::string::npos)
        << over.failed_checks();
    EXPECT_NE(over.failed_checks().find("above a stability limit"), std::string::npos);
}

TEST(SphSimulator, RefusesParticlesWhoseRadiusIsNotHalfTheSmoothingLength) {
    auto sets = small_dam_break(EquationOfState::Tait);
    sets.active().group(kFluid).attribute("radius").set(3, 0.1f);
    EXPECT_THROW(SphSimulator(testing::test_context(), std::move(sets)), Error);
}

// A read-only command (commands::Read, the viewer's snapshot) every step: the state goes to the
// host and nothing comes back, so both programs go on from their device state — the same bits as
// a run without the reads, no extra neighbour build (readable) or cell sort (fast). An ordinary
// Custom may change the data: the readable program builds its lists again, the fast one enters
// (and sorts) again.
TEST(SphSimulator, ReadCommandsLeaveTheRunAsItWas) {
    constexpr int kSteps = 30;
    enum class Commands { None, Read, Custom };
    struct Run {
        std::vector<Float3> state;
        std::uint64_t searches = 0;  // neighbour builds (readable) or cell sorts (fast)
    };
    for (const char* name : {"readable", "fast"}) {
        const auto run = [name](Commands commands) {
            SphSimulator simulator(testing::test_context(),
                                   small_dam_break(EquationOfState::Tait, 0, 0.1), program(name));
            for (int step = 0; step < kSteps; ++step) {
                if (commands == Commands::Read)
                    simulator.submit(commands::Read{"snapshot", [](const Simulator&) {}});
                else if (commands == Commands::Custom)
                    simulator.submit(commands::Custom{"no-op", [](Simulator&) {}});
                simulator.run_iterations(1);
            }
            Run result;
            const auto* fast = simulator.fast_step_driver();
            result.searches = fast ? fast->statistics().sorts : simulator.neighbour_builds();
            simulator.copy_to_host();
            const auto& fluid = simulator.data_sets().active().group(kFluid);
            for (std::size_t i = 0; i < fluid.size(); ++i) {
                result.state.push_back(fluid.attribute("position").at<Float3>(i));
                result.state.push_back(fluid.attribute("velocity").at<Float3>(i));
            }
            return result;
        };
        const Run none = run(Commands::None), read = run(Commands::Read);
        ASSERT_EQ(read.state.size(), none.state.size());
        for (std::size_t k = 0; k < none.state.size(); ++k) {
            const auto a = read.state[k], b = none.state[k];
            ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << name << ", entry " << k;
        }
        EXPECT_EQ(read.searches, none.searches) << name;
        EXPECT_LT(none.searches, std::uint64_t{kSteps}) << name;
        EXPECT_GE(run(Commands::Custom).searches, std::uint64_t{kSteps}) << name;
    }
}

}  // namespace
}  // namespace viper::sph
