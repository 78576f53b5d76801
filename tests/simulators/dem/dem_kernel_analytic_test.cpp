// Specification: the OpenCL DEM kernels meet the analytic checks of docs/physics.md — collisions
// against the exact clamped damped oscillator, sliding → rolling at 5/7 v_0, momentum and
// energy conservation — with the bodies near the origin and far from it (|x| = 1000, where
// plain float32 positions would fail).
//
// Tolerances are those the float CPU reference meets, derived in dem_reference_collision_test
// and dem_reference_rolling_test: 0.2% on e and t_f at 50 steps per contact and ζ = 0.05 (the
// half-step damper's first-order error is −0.174% on t_f there), 3e-5 on the rolling speed
// (float velocities round the same way at every Coulomb kick), 1e-6 on ωR/v at the end.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "libcompute/simulators/dem/dem_analytic.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "simulators/dem/dem_scenarios.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

struct Placement {
    std::string name;
    Double3 offset;
    Double3 direction;  // line of centres, or the wall normal
};

std::string placement_name(const ::testing::TestParamInfo<Placement>& info) {
    return info.param.name;
}

Eigen::Vector3d vec(const Float3& v) {
    return {v.x, v.y, v.z};
}
Eigen::Vector3d vec(const Double3& v) {
    return {v[0], v[1], v[2]};
}

std::unique_ptr<DemSimulator> simulate(DataSet data_set) {
    DataSets sets;
    sets.add(std::move(data_set));
    return std::make_unique<DemSimulator>(testing::test_context(), std::move(sets));
}

struct Collision {
    double restitution = 0;
    double duration = 0;
    CollisionOutcome expected;
    double momentum_change = 0;  // |Σ m v (end) − Σ m v (start)| / Σ m |v| (start)
    double final_gap = 0;
};

// Runs a collision to t_0 + 2 t_f and measures e and t_f from the force-free final state (for
// the clamped law ξ(t) = ξ̇_f (t − t_f − c/k) after separation; dem_reference_collision_test).
Collision collide(DataSet data_set, int steps_before_touch, double touch_fraction,
                  int steps_per_contact, bool wall) {
    const double touch = scenarios::touch_time(data_set, steps_before_touch, touch_fraction);
    const auto m0 = material(data_set, 0);
    const double k = m0.stiffness, c = m0.normal_damping;
    auto simulator = simulate(std::move(data_set));
    auto& set = simulator->data_sets().active();
    const auto& spheres = set.group(kSpheres);
    const auto& walls = set.group(kWalls);
    auto state = [&](std::size_t i) {
        return std::pair{vec(centre(spheres, i)), vec(spheres.attribute("velocity").at<Float3>(i))};
    };
    const double m_0 = spheres.attribute("mass").at<float>(0);
    const double m_1 = wall ? 0.0 : double(spheres.attribute("mass").at<float>(1));
    const double r_0 = spheres.attribute("radius").at<float>(0);
    const double r_1 = wall ? 0.0 : double(spheres.attribute("radius").at<float>(1));
    auto measure = [&](double& approach_or_rate, double& overlap, Eigen::Vector3d& momentum) {
        const auto [x0, v0] = state(0);
        Eigen::Vector3d n, v_rel;
        if (wall) {
            n = vec(walls.attribute("normal").at<Float3>(0));
            v_rel = v0;
            overlap = r_0 - (x0 - vec(walls.attribute("point").at<Float3>(0))).dot(n);
            momentum = m_0 * v0;
        } else {
            const auto [x1, v1] = state(1);
            n = (x0 - x1).normalized();
            v_rel = v0 - v1;
            overlap = r_0 + r_1 - (x0 - x1).norm();
            momentum = m_0 * v0 + m_1 * v1;
        }
        approach_or_rate = -v_rel.dot(n);
    };
    Collision o;
    double approach = 0, overlap = 0;
    Eigen::Vector3d p_start, p_end;
    measure(approach, overlap, p_start);
    const double scale = m_0 * state(0).second.norm() + (wall ? 0.0 : m_1 * state(1).second.norm());
    const int steps = steps_before_touch + 2 * steps_per_contact;
    simulator->run_iterations(static_cast<std::uint64_t>(steps));
    simulator->copy_to_host();
    double xi_dot = 0;
    measure(xi_dot, overlap, p_end);
    const double dt = set.parameters().as<float>("dt");
    o.restitution = -xi_dot / approach;
    o.duration = steps * dt - c / k - overlap / xi_dot - touch;
    const double m_eff = wall ? m_0 : effective_mass(m_0, m_1);
    o.expected = clamped_collision(contact_oscillator(k, c, m_eff));
    o.momentum_change = (p_end - p_start).norm() / scale;
    o.final_gap = -overlap;
    return o;
}

// Unequal spheres (m_eff = 2/3 kg), ζ = 0.05.
Collision head_on(const Placement& placement, int steps_per_contact) {
    scenarios::HeadOnOptions o;
    o.offset = placement.offset;
    o.axis = placement.direction;
    o.radius_1 = 0.4;
    o.mass_1 = 2;
    o.zeta = 0.05;
    o.steps_per_contact = steps_per_contact;
    return collide(scenarios::head_on_collision(o), o.steps_before_touch, o.touch_fraction,
                   o.steps_per_contact, false);
}

class KernelHeadOnCollision : public ::testing::TestWithParam<Placement> {};

TEST_P(KernelHeadOnCollision, MatchesTheClampedSolutionWithinTwoPerMille) {
    const auto c = head_on(GetParam(), 50);
    EXPECT_GT(c.final_gap, 0);
    EXPECT_LT(std::abs(c.restitution / c.expected.restitution - 1), 2e-3);
    EXPECT_LT(std::abs(c.duration / c.expected.duration - 1), 2e-3);
    // Momentum: the pair forces are equal and opposite up to float rounding of each gather
    // (≤ a few ε of the force per step, ~100 steps): 1e-5 of Σ m|v|.
    EXPECT_LT(c.momentum_change, 1e-5);
}

TEST_P(KernelHeadOnCollision, ErrorShrinksWithTheTimeStep) {
    // First order (the half-step damper): each halving of dt about halves the error.
    double previous_e = 1, previous_t = 1;
    for (const int steps : {50, 100, 200}) {
        const auto c = head_on(GetParam(), steps);
        const double error_e = std::abs(c.restitution / c.expected.restitution - 1);
        const double error_t = std::abs(c.duration / c.expected.duration - 1);
        EXPECT_LT(error_e, 0.7 * previous_e) << steps << " steps per contact";
        EXPECT_LT(error_t, 0.7 * previous_t) << steps << " steps per contact";
        previous_e = error_e;
        previous_t = error_t;
    }
}

class KernelWallCollision : public ::testing::TestWithParam<Placement> {};

TEST_P(KernelWallCollision, MatchesTheClampedSolutionWithinTwoPerMille) {
    scenarios::WallImpactOptions o;
    o.offset = GetParam().offset;
    o.normal = GetParam().direction;
    o.zeta = 0.05;
    o.steps_per_contact = 50;
    const auto c = collide(scenarios::wall_impact(o), o.steps_before_touch, o.touch_fraction,
                           o.steps_per_contact, true);
    EXPECT_GT(c.final_gap, 0);
    EXPECT_LT(std::abs(c.restitution / c.expected.restitution - 1), 2e-3);
    EXPECT_LT(std::abs(c.duration / c.expected.duration - 1), 2e-3);
}

const auto kPlacements = ::testing::Values(
    Placement{"AtOrigin", {0, 0, 0}, {1, 0, 0}}, Placement{"AtX1000", {1000, 0, 0}, {1, 0, 0}},
    Placement{"AtY1000", {0.25, -1000, 0}, {0, 1, 0}},
    Placement{"DiagonalAt1000", {1000, -1000, 1000}, {1, 2, -2}});
INSTANTIATE_TEST_SUITE_P(Placements, KernelHeadOnCollision, kPlacements, placement_name);
INSTANTIATE_TEST_SUITE_P(Placements, KernelWallCollision, kPlacements, placement_name);

class KernelSlidingToRolling : public ::testing::TestWithParam<Placement> {};

TEST_P(KernelSlidingToRolling, EndsRollingAtFiveSevenths) {
    // 1000 steps ≈ 2 t_r (dem_reference_rolling_test: the Coulomb phase ends near step 487).
    scenarios::SlidingOptions o;
    o.offset = GetParam().offset;
    auto simulator = simulate(scenarios::sliding_sphere(o));
    simulator->run_iterations(1000);
    simulator->copy_to_host();
    const auto& spheres = simulator->data_sets().active().group(kSpheres);
    const double v = spheres.attribute("velocity").at<Float3>(0).x;
    const double spin = -spheres.attribute("angular_velocity").at<Float3>(0).z *
                        double(spheres.attribute("radius").at<float>(0));
    EXPECT_NEAR(v / (5.0 / 7.0 * o.speed), 1, 3e-5);
    EXPECT_NEAR(spin / v, 1, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Placements, KernelSlidingToRolling,
                         ::testing::Values(Placement{"AtOrigin", {0, 0, 0}, {0, 1, 0}},
                                           Placement{"AtX1000", {1000, 0, 0}, {0, 1, 0}},
                                           Placement{"AtY1000", {0, 1000, 0}, {0, 1, 0}}),
                         placement_name);

TEST(KernelElasticGas, TotalEnergyDriftsLessThanOnePerMille) {
    // 27 undamped spheres in a box, 10^4 steps at 50 steps per contact: the float reference
    // drifts 2.2e-4 of the initial kinetic energy (dem_reference_energy_test), bound 1e-3.
    scenarios::ElasticGasOptions o;
    auto simulator = simulate(scenarios::elastic_gas(o));
    // Energies of the device state, evaluated in double by the reference's diagnostics.
    auto energies = [&] {
        simulator->copy_to_host();
        const auto r = load_reference<double>(simulator->data_sets().active());
        return std::pair{kinetic_energy(r),
                         kinetic_energy(r) + potential_energy(r) + elastic_energy(r)};
    };
    const auto [k0, e0] = energies();
    double worst = 0;
    for (int block = 0; block < 10; ++block) {
        simulator->run_iterations(1000);
        worst = std::max(worst, std::abs(energies().second - e0) / k0);
    }
    EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace viper::dem
