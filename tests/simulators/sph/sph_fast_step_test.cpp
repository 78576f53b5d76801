// Specification: the fast SPH step (kernels/sph/sph_fast_step.cl, SphFastStep) integrates the
// model of docs/sph.md like the CPU reference (SphReference<double>, the same equations in double
// with exact centres) to float rounding, per attribute after 1, 10 and 100 steps, whatever the
// order the particles come in, with walls, surface tension on and off, Tait and ideal gas; it
// hands the state back in the original particle order and repeats bit for bit.
//
// Units of the comparison. The fast step sums ~30 neighbour terms per particle in float, in
// cell order. Densities are sums of positive terms, compared in units of ρ0. Pressure differences
// are amplified by the EOS slope dp/dρ = c0² (Tait at rest, and the ideal gas's k), so they are
// compared in units of ρ0 c0². Pair forces cancel to a net ~m g out of terms ~m c0²/h each, so
// their error is compared with the scale of a pair term, m c0²/h (docs/sph.md: the total
// internal force cancels only to rounding). Positions in units of h, velocities of c0. The
// bounds themselves are multiples of how far the float reference strays (expect_within).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/simulators/sph/sph_fast_step.hpp"
#include "libcompute/simulators/sph/sph_reference.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "support/test_context.hpp"

namespace viper::sph {
namespace {

using Reference = SphReference<double>;

// A fluid as the device receives it: float hi/lo centres and velocities (the data model's
// attributes), with its parameters.
struct Scene {
    FluidParameters fluid;
    std::vector<cl_float4> position, position_low, velocity;
    std::size_t size() const { return position.size(); }
};

cl_float4 f4(double x, double y, double z) {
    return cl_float4{{float(x), float(y), float(z), 0.f}};
}

Scene scene_of(const DataSet& set) {
    Scene scene;
    scene.fluid = fluid_parameters(set);
    const auto& group = set.group(kFluid);
    for (std::size_t i = 0; i < group.size(); ++i) {
        const auto& hi = group.attribute("position").at<Float3>(i);
        const auto& lo = group.attribute("position_low").at<Float3>(i);
        const auto& v = group.attribute("velocity").at<Float3>(i);
        scene.position.push_back(f4(hi.x, hi.y, hi.z));
        scene.position_low.push_back(f4(lo.x, lo.y, lo.z));
        scene.velocity.push_back(f4(v.x, v.y, v.z));
    }
    return scene;
}

// The dam break of sph_scenes.hpp (Martin & Moyce), coarse: a 20 x 40 x 6 column = 4800
// particles, resting against the x = 0 wall and the floor.
Scene dam_break(EquationOfState eos = EquationOfState::Tait) {
    DataSet set("dam break");
    DamBreakSpec spec;
    spec.equation_of_state = eos;
    build_dam_break(set, spec);
    return scene_of(set);
}

Reference reference_of(const Scene& scene) {
    std::vector<Double3> centres;
    std::vector<Reference::Vec> velocities;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        Double3 c;
        for (int a = 0; a < 3; ++a)
            c[a] = double(scene.position[i].s[a]) + double(scene.position_low[i].s[a]);
        centres.push_back(c);
        velocities.push_back({double(scene.velocity[i].s[0]), double(scene.velocity[i].s[1]),
                              double(scene.velocity[i].s[2])});
    }
    Reference reference(scene.fluid, std::move(centres), std::move(velocities));
    reference.evaluate_forces();
    return reference;
}

// What leave() wrote back.
struct DeviceState {
    std::vector<cl_float4> position, position_low, velocity, force;
    std::vector<float> density, pressure;
};

// Device buffers holding a scene's state (the data model's simulation buffers, in tests).
class Buffers {
  public:
    Buffers(const Scene& scene, const Reference& primed)
        : buffers_(testing::test_context().buffers()) {
        const auto n = scene.size();
        std::vector<cl_float4> force(n);
        std::vector<float> density(n), pressure(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& f = primed.forces()[i];
            force[i] = f4(f[0], f[1], f[2]);
            density[i] = float(primed.densities()[i]);
            pressure[i] = float(primed.pressures()[i]);
        }
        binding.count = static_cast<std::uint32_t>(n);
        binding.position = upload("position", scene.position);
        binding.position_low = upload("position_low", scene.position_low);
        binding.velocity = upload("velocity", scene.velocity);
        binding.force = upload("force", force);
        binding.density = upload("density", density);
        binding.pressure = upload("pressure", pressure);
    }
    ~Buffers() {
        for (BufferId id : {binding.position, binding.position_low, binding.velocity, binding.force,
                            binding.density, binding.pressure})
            buffers_.destroy(id);
    }
    Buffers(const Buffers&) = delete;
    Buffers& operator=(const Buffers&) = delete;

    DeviceState read() const {
        return {buffers_.read_all<cl_float4>(binding.position),
                buffers_.read_all<cl_float4>(binding.position_low),
                buffers_.read_all<cl_float4>(binding.velocity),
                buffers_.read_all<cl_float4>(binding.force),
                buffers_.read_all<float>(binding.density),
                buffers_.read_all<float>(binding.pressure)};
    }

    SphFastBinding binding;

  private:
    template <class T>
    BufferId upload(const char* name, const std::vector<T>& values) {
        const auto id = buffers_.create(std::string("sph fast test ") + name,
                                        std::max<std::size_t>(values.size(), 1) * sizeof(T));
        buffers_.write(id, std::span<const T>(values));
        return id;
    }
    BufferManager& buffers_;
};

vp_sph_params params_of(const Scene& scene) {
    return device_parameters(scene.fluid, static_cast<std::uint32_t>(scene.size()));
}

// The largest differences between the device state and the reference, each in its unit.
struct Differences {
    double position = 0;  // / h
    double velocity = 0;  // / c0
    double force = 0;     // / (m c0² / h), the scale of one pair term
    double density = 0;   // / ρ0
    double pressure = 0;  // / (ρ0 c0²)
};

Differences compare(const DeviceState& device, const Reference& reference) {
    const auto& fluid = reference.fluid();
    const double h = fluid.smoothing_length, c0 = speed_of_sound(fluid);
    const double pair_force = fluid.particle_mass * c0 * c0 / h;
    Differences d;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            const double x = double(device.position[i].s[a]) + double(device.position_low[i].s[a]);
            d.position = std::max(d.position, std::abs(x - reference.centres()[i][a]) / h);
            d.velocity = std::max(
                d.velocity, std::abs(device.velocity[i].s[a] - reference.velocities()[i][a]) / c0);
            d.force = std::max(
                d.force, std::abs(device.force[i].s[a] - reference.forces()[i][a]) / pair_force);
        }
        d.density = std::max(
            d.density, std::abs(device.density[i] - reference.densities()[i]) / fluid.rest_density);
        d.pressure = std::max(d.pressure, std::abs(device.pressure[i] - reference.pressures()[i]) /
                                              (fluid.rest_density * c0 * c0));
    }
    return d;
}

// The same state as the device would hold it (float centre pairs), from a float reference.
DeviceState state_of(const SphReference<float>& reference) {
    DeviceState state;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const auto& c = reference.centres()[i];
        const auto hi = f4(c[0], c[1], c[2]);
        state.position.push_back(hi);
        state.position_low.push_back(f4(c[0] - hi.s[0], c[1] - hi.s[1], c[2] - hi.s[2]));
        const auto& v = reference.velocities()[i];
        state.velocity.push_back(f4(v[0], v[1], v[2]));
        const auto& f = reference.forces()[i];
        state.force.push_back(f4(f[0], f[1], f[2]));
        state.density.push_back(reference.densities()[i]);
        state.pressure.push_back(reference.pressures()[i]);
    }
    return state;
}

// The yardstick: SphReference<float>, the same equations in float in the reference's order,
// differs from the double reference by D_float. Both float programs round every sum of ~30
// terms at ~1e-7 relative, and the flow amplifies such differences alike (the stiff EOS and the
// walls, k_w = (c0/d_w)², turn a position difference δ into a force difference
// ~(h/d_w)² δ/h = 14 δ/h in units of m c0²/h), so the fast step must stay within a small
// multiple of D_float, plus a floor of one evaluation's rounding for when D_float happens to be
// tiny (densities ~1e-6 ρ0; forces ~1e-7 to 4e-6 m c0²/h; positions and velocities ~1e-8 h and
// c0 per step). The velocity and force floors are wider (5e-6 c0 per step, 5e-4 m c0²/h): after
// 10 steps of the unclamped ideal-gas case, whose surface pressures are negative and grow
// unstably, the two float programs were measured 1.6e-5 c0 and 1.5e-4 m c0²/h apart while the
// float reference happened to stay within 2.7e-7 c0 of the double one; a wrong force term moves
// velocities by ~1e-2 c0 in one step.
// - Compensated pair distances (tanks far from the origin): 4 D_float (measured up to 2.5).
// - Pair distances from the high parts (the default near the origin): those drop up to
//   ε = ulp(x)/2 ≈ 3e-6 h at the 0.5 m of the test tank, twenty times the float rounding of a
//   term (1.5e-7), so 20 D_float (measured up to ~9 D_float, densities 1.7e-6 ρ0 ≈ 0.6 ε).
void expect_within(const Differences& fast, const Differences& single, int steps,
                   bool compensated) {
    const double k = compensated ? 4 : 20;
    EXPECT_LT(fast.position, k * single.position + 2e-8 * steps) << "position / h";
    EXPECT_LT(fast.velocity, k * single.velocity + 5e-6 * steps) << "velocity / c0";
    EXPECT_LT(fast.force, k * single.force + 5e-4) << "force / (m c0²/h)";
    EXPECT_LT(fast.density, k * single.density + 1e-5) << "density / rho0";
    EXPECT_LT(fast.pressure, k * single.pressure + 1e-5) << "pressure / (rho0 c0²)";
}

// Runs the fast step, the double reference and the float reference side by side, comparing
// after each count of `checks`; returns the fast step's statistics at the end. `spring`, when
// given, pulls the tank (moving_boundary.hpp): the driver advances the boundary before each step
// and passes the displaced tank, as SphSimulator does; the references advance their own.
SphFastStatistics expect_follows_reference(const Scene& scene, std::initializer_list<int> checks,
                                           float skin = 0.1f,
                                           const BoundarySpring* spring = nullptr) {
    auto reference = reference_of(scene);
    auto single = SphReference<float>(scene.fluid, reference.centres(), [&] {
        std::vector<SphReference<float>::Vec> v;
        for (const auto& u : reference.velocities())
            v.push_back({float(u[0]), float(u[1]), float(u[2])});
        return v;
    }());
    single.evaluate_forces();
    MovingBoundary boundary;
    if (spring) {
        reference.set_boundary(boundary, *spring);
        single.set_boundary(boundary, *spring);
    }
    Buffers buffers(scene, reference);
    SphFastStep fast(testing::test_context(), 16, skin);
    auto params = params_of(scene);
    fast.enter(buffers.binding, params);
    EXPECT_EQ(fast.compensated_pairs(), needs_compensated_pairs(params));
    int done = 0;
    for (const int steps : checks) {
        for (; done < steps; ++done) {
            if (spring) {
                advance(boundary, *spring, params.dt);
                params = device_parameters(scene.fluid, params.particle_count, boundary);
            }
            fast.step(params);
            reference.step();
            single.step();
        }
        if (spring) {
            EXPECT_EQ(reference.boundary().offset, boundary.offset);
            EXPECT_EQ(single.boundary().velocity, boundary.velocity);
        }
        fast.leave();
        SCOPED_TRACE("after " + std::to_string(steps) + " steps");
        expect_within(compare(buffers.read(), reference), compare(state_of(single), reference),
                      steps, fast.compensated_pairs());
    }
    const auto statistics = fast.statistics();
    EXPECT_EQ(statistics.broken_clusters, 0u);
    return statistics;
}

TEST(SphFastStep, DamBreakFollowsTheReferenceFor1_10_100Steps) {
    const auto scene = dam_break();
    ASSERT_GE(scene.size(), 2000u);
    expect_follows_reference(scene, {1, 10, 100});
}

TEST(SphFastStep, FollowsTheReferenceWithTheIdealGasLaw) {
    // Without the clamp the surface layer's density deficit gives negative pressures from the
    // first step on (with it, the column starts at p = 0 everywhere: rho < rho0 on the lattice).
    auto scene = dam_break(EquationOfState::IdealGas);
    scene.fluid.clamp_negative_pressure = false;
    expect_follows_reference(scene, {1, 10});
}

TEST(SphFastStep, FollowsTheReferenceWithTaitUnclamped) {
    auto scene = dam_break(EquationOfState::Tait);
    scene.fluid.clamp_negative_pressure = false;
    expect_follows_reference(scene, {1, 10});
}

TEST(SphFastStep, FollowsTheReferenceWithSurfaceTension) {
    auto scene = dam_break();
    // Müller's σ for water-like fluids is ~0.07 N/m; 1 makes the force well visible against
    // pressure at this resolution (threshold: fluid_for_spacing's 0.2/h).
    scene.fluid.surface_tension = 1.0;
    auto reference = reference_of(scene);
    // Surface tension acts on the free surface of the column: the test sees it.
    auto without = scene;
    without.fluid.surface_tension = 0;
    const auto plain = reference_of(without);
    double changed = 0;
    for (std::size_t i = 0; i < scene.size(); ++i)
        for (int a = 0; a < 3; ++a)
            changed = std::max(changed, std::abs(reference.forces()[i][a] - plain.forces()[i][a]));
    ASSERT_GT(changed, 1e-3 * scene.fluid.particle_mass * 9.81);
    expect_follows_reference(scene, {1, 10});
}

TEST(SphFastStep, FollowsTheReferenceNearTheWalls) {
    // A block pushed into the corner x = y = z = 0 of its tank, its outer layers inside the
    // walls' range d_w, moving into them: the penalty force and its damping both act.
    DataSet set("corner");
    auto fluid = fluid_for_spacing(0.01, 20.0);
    fluid.gravity = {0, -9.81, 0};
    fluid.domain_min = {0, 0, 0};
    fluid.domain_max = {0.2, 0.2, 0.2};
    make_sph_data_set(set, fluid);
    const double s = 0.01, inset = -0.3 * s;  // first layer 0.2 s from the walls (d_w = s/2)
    add_lattice_block(set, {inset, inset, inset}, {0.12, 0.1, 0.12}, s, {-0.5, -0.5, -0.5});
    const auto scene = scene_of(set);
    ASSERT_GE(scene.size(), 1000u);
    expect_follows_reference(scene, {1, 10});
}

TEST(SphFastStep, FollowsTheReferenceWhenPushedInAPulledTank) {
    // The corner block of the test above, pushed along z by m · 5 m/s² (external_force) while its
    // tank is pulled toward −x by 2 cm (τ = 0.01 s): the walls at x = 0 recede, those at x = 0.2
    // come closer, the dashpots damp the velocity relative to them.
    DataSet set("pulled corner");
    auto fluid = fluid_for_spacing(0.01, 20.0);
    fluid.gravity = {0, -9.81, 0};
    fluid.domain_min = {0, 0, 0};
    fluid.domain_max = {0.2, 0.2, 0.2};
    fluid.external_force = {0, 0, 5 * fluid.particle_mass};
    make_sph_data_set(set, fluid);
    const double s = 0.01, inset = -0.3 * s;
    add_lattice_block(set, {inset, inset, inset}, {0.12, 0.1, 0.12}, s, {-0.5, -0.5, -0.5});
    const auto scene = scene_of(set);
    BoundarySpring spring;
    spring.target = {-0.02f, 0, 0};
    spring.response_time = 0.01f;
    expect_follows_reference(scene, {1, 10, 30}, 0.1f, &spring);
}

TEST(SphFastStep, ShuffledInputOfAnyCountGivesTheSameResultsInTheCallersOrder) {
    auto scene = dam_break();
    // 4793 particles (without the last 7 the generator made): the last cluster has padding
    // lanes.
    std::vector<std::size_t> order(scene.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    order.erase(std::remove_if(order.begin(), order.end(),
                               [&](std::size_t i) { return i >= scene.size() - 7; }),
                order.end());
    ASSERT_NE(order.size() % 16, 0u);
    Scene shuffled = scene;
    shuffled.position.resize(order.size());
    shuffled.position_low.resize(order.size());
    shuffled.velocity.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        shuffled.position[i] = scene.position[order[i]];
        shuffled.position_low[i] = scene.position_low[order[i]];
        shuffled.velocity[i] = scene.velocity[order[i]];
    }
    // The reference of the shuffled scene has the shuffled indices: leave() must write
    // particle i back to index i of the caller's order for the comparison to hold.
    expect_follows_reference(shuffled, {1, 10});
}

TEST(SphFastStep, RepeatsBitForBitAndLeaveDoesNotDisturbTheRun) {
    const auto scene = dam_break();
    const auto primed = reference_of(scene);
    const auto params = params_of(scene);
    auto run = [&](bool leave_midway) {
        Buffers buffers(scene, primed);
        SphFastStep fast(testing::test_context());
        fast.enter(buffers.binding, params);
        for (int s = 0; s < 20; ++s) {
            fast.step(params);
            if (leave_midway && s % 7 == 3)
                fast.leave();
        }
        fast.leave();
        return buffers.read();
    };
    const auto a = run(false), b = run(true);
    auto same = [](const auto& x, const auto& y) {
        return x.size() == y.size() &&
               std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
    };
    EXPECT_TRUE(same(a.position, b.position));
    EXPECT_TRUE(same(a.position_low, b.position_low));
    EXPECT_TRUE(same(a.velocity, b.velocity));
    EXPECT_TRUE(same(a.force, b.force));
    EXPECT_TRUE(same(a.density, b.density));
    EXPECT_TRUE(same(a.pressure, b.pressure));
}

TEST(SphFastStep, LeaveBeforeAnyStepKeepsTheCallersState) {
    const auto scene = dam_break();
    const auto primed = reference_of(scene);
    Buffers buffers(scene, primed);
    const auto before = buffers.read();
    SphFastStep fast(testing::test_context());
    fast.enter(buffers.binding, params_of(scene));
    fast.leave();
    const auto after = buffers.read();
    EXPECT_EQ(std::memcmp(before.position.data(), after.position.data(),
                          before.position.size() * sizeof(cl_float4)),
              0);
    EXPECT_EQ(std::memcmp(before.velocity.data(), after.velocity.data(),
                          before.velocity.size() * sizeof(cl_float4)),
              0);
}

TEST(SphFastStep, ResortsWhenParticlesMoveAndFindsEveryNeighbour) {
    // The dam break started with a sideways speed of c0/10 (2 m/s; dt = 6.3e-5 s, the walls'
    // limit): particles cross skin/2 = 0.1 h every ~8 steps, so the step must re-sort (at
    // least 3 times in 30 steps) and still follow the reference.
    auto scene = dam_break();
    const double v0 = 0.1 * speed_of_sound(scene.fluid);
    for (auto& v : scene.velocity)
        v.s[0] = float(v0);
    const auto statistics = expect_follows_reference(scene, {30}, 0.2f);
    EXPECT_GE(statistics.sorts, 3u);
    // Every neighbour is found: the interior of the lattice (h = 1.9 s) has 26 within h.
    EXPECT_EQ(statistics.max_neighbours, 26u);
    EXPECT_GT(statistics.mean_candidates, statistics.mean_neighbours);
}

TEST(SphFastStep, UsesCompensatedPairsInATankFarFromTheOrigin) {
    // The dam break moved by 100 m along x: ulp(100)/2 = 7e-6 m is 7e-4 h, too coarse for
    // pair distances from the high parts alone.
    auto scene = dam_break();
    for (auto* corner : {&scene.fluid.domain_min, &scene.fluid.domain_max})
        (*corner)[0] += 100;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const double x = double(scene.position[i].s[0]) + scene.position_low[i].s[0] + 100;
        scene.position[i].s[0] = float(x);
        scene.position_low[i].s[0] = float(x - double(scene.position[i].s[0]));
    }
    ASSERT_TRUE(needs_compensated_pairs(params_of(scene)));
    ASSERT_FALSE(needs_compensated_pairs(params_of(dam_break())));
    expect_follows_reference(scene, {1, 10});
}

TEST(SphFastStep, WidthEightAgreesWithWidthSixteen) {
    const auto scene = dam_break();
    const auto primed = reference_of(scene);
    const auto params = params_of(scene);
    auto run = [&](unsigned width) {
        Buffers buffers(scene, primed);
        SphFastStep fast(testing::test_context(), width);
        fast.enter(buffers.binding, params);
        for (int s = 0; s < 5; ++s)
            fast.step(params);
        fast.leave();
        return buffers.read();
    };
    const auto a = run(16), b = run(8);
    // Same cell order and the same pair terms, but other clusters, so other candidate lists
    // and another order of each sum: differences of float rounding only (~1e-7 ρ0 per
    // evaluation, 5 steps; the bound leaves room for the flow's amplification, see
    // expect_within).
    double worst = 0;
    for (std::size_t i = 0; i < scene.size(); ++i)
        worst = std::max(worst, double(std::abs(a.density[i] - b.density[i])));
    EXPECT_LT(worst, 1e-5 * scene.fluid.rest_density);
}

TEST(SphFastStep, RejectsUnsupportedWidthsAndStepBeforeEnter) {
    EXPECT_THROW(SphFastStep(testing::test_context(), 4), Error);
    SphFastStep fast(testing::test_context());
    vp_sph_params params{};
    EXPECT_THROW(fast.step(params), Error);
}

}  // namespace
}  // namespace viper::sph
