// dem_reference_collision_test.cpp — head-on and wall collisions of the CPU reference against
// the exact clamped damped oscillator (dem_analytic.hpp; docs/physics.md "Exact solutions").
//
// Measurement. First touch is placed at t_0 = 4.5 Δt (half a step, where the damper's switch-on
// impulse error c v_0 Δt (φ − ½) vanishes; docs/physics.md). After the force ends the bodies move
// force-free, and for the clamped law ξ(t) = ξ̇_f (t − t_f − c/k) there (ξ(t_f) = −(c/k) ξ̇_f).
// So from the state at the end, T = (4 + 2N) Δt ≈ t_0 + 2 t_f (N steps per contact):
// e = −ξ̇_f/v_0 and t_f = T − c/k − ξ(T)/ξ̇_f − t_0, no interpolation between steps.
//
// Expected discretisation error (derived, and measured in the comments). docs/dem.md evaluates
// the damper with the half-step velocity, c v(t − Δt/2) ≈ c v − (cΔt/2) a: the contact behaves
// as if m_eff were m_eff(1 − βΔt). That gives first-order errors δt_f/t_f ≈ −βΔt/2 = −ζω_0Δt/2
// and δe/e = O(ζ²ω_0Δt); what remains against the modified solution is the second-order Verlet
// phase error (ω_0Δt)²/24 ≈ 1.6e-4 at 50 steps per contact (ω_0Δt ≈ π/50). With ζ = 0.05 at 50
// steps: t_f −0.174%, e −0.021% (both within 0.2%; ζ ≥ 0.06 would put t_f beyond 0.2%).
//
// Float. Overlaps are computed from compensated positions, so their error is ε·|x_i − x_j|
// (ε = 2⁻²⁴), not ε·|x|: 6e-8 m against ξ_max = v_0/ω_0 ≈ 2.5e-3 m here. The resulting force noise
// random-walks over N steps to δe ≈ √N ω_0Δt ε(R_i + R_j)/ξ_max ≈ 9e-6 at N = 50 (computed per
// run as float_noise; the float tests allow 4× it). Plain float positions at x = 1000 (spacing
// 6.1e-5 m) would be a thousand times worse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include "libcompute/simulators/dem/dem_analytic.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "simulators/dem/dem_scenarios.hpp"

namespace viper::dem {
namespace {

constexpr double kFloatEpsilon = 0x1p-24;  // unit roundoff of float
constexpr double kDoubleEpsilon = 0x1p-53;

enum class Precision { Float, Double };

// Where the collision happens, and along which direction.
struct Placement {
    std::string name;
    Precision precision;
    Double3 offset;
    Double3 direction;  // line of centres, or the wall normal
};

std::vector<Placement> placements() {
    std::vector<Placement> result;
    for (const Precision p : {Precision::Float, Precision::Double}) {
        const std::string prefix = p == Precision::Float ? "Float" : "Double";
        result.push_back({prefix + "AtOrigin", p, {0, 0, 0}, {1, 0, 0}});
        result.push_back({prefix + "AtX1000", p, {1000, 0, 0}, {1, 0, 0}});
        result.push_back({prefix + "AtY1000", p, {0.25, -1000, 0}, {0, 1, 0}});
        result.push_back({prefix + "DiagonalAt1000", p, {1000, -1000, 1000}, {1, 2, -2}});
    }
    return result;
}

std::string placement_name(const ::testing::TestParamInfo<Placement>& info) {
    return info.param.name;
}

struct Outcome {
    double restitution = 0;      // measured
    double duration = 0;         // measured t_f
    CollisionOutcome expected;   // exact clamped solution of the stored k, c, m_eff
    CollisionOutcome modified;   // the same for m_eff(1 − βΔt) (see the file comment)
    double momentum_change = 0;  // |Σ m v (end) − Σ m v (start)|
    double momentum_scale = 0;   // Σ m|v| at the start
    double contact_steps = 0;    // t_f / Δt
    double final_force = 0;      // |F| at the end (must be 0: separated)
    double final_gap = 0;        // −ξ at the end (must be > 0)
    double float_noise = 0;      // the float force-noise estimate of δe (0 for double)
};

double relative_error(double measured, double expected) {
    return measured / expected - 1;
}

// The final state of one collision; `wall` selects sphere–wall (sphere 0 and wall 0), else
// sphere 0 against sphere 1.
template <class Real>
Outcome run(const DataSet& data_set, double touch, int steps, bool wall) {
    ReferenceSystem<Real> s = load_reference<Real>(data_set);
    const auto normal = [&]() -> Eigen::Vector3d {
        return wall ? s.wall_normal[0].template cast<double>()
                    : Eigen::Vector3d((s.centre(0) - s.centre(1)).normalized());
    };
    const auto relative_velocity = [&]() -> Eigen::Vector3d {
        const Eigen::Vector3d v0 = s.velocity[0].template cast<double>();
        return wall ? v0 : Eigen::Vector3d(v0 - s.velocity[1].template cast<double>());
    };
    const auto overlap = [&]() {
        if (wall)
            return double(s.radius[0]) -
                   (s.centre(0) - s.wall_point[0].template cast<double>()).dot(normal());
        return double(s.radius[0]) + double(s.radius[1]) - (s.centre(0) - s.centre(1)).norm();
    };
    const double m_eff =
        wall ? double(s.mass[0]) : effective_mass(double(s.mass[0]), double(s.mass[1]));
    const double k = s.pair(0, 0).stiffness, c = s.pair(0, 0).normal_damping;
    const double dt = s.dt;

    Outcome o;
    const double approach = -relative_velocity().dot(normal());
    const Eigen::Vector3d p0 = total_momentum(s);
    for (std::size_t i = 0; i < s.size(); ++i)
        o.momentum_scale += double(s.mass[i]) * s.velocity[i].template cast<double>().norm();

    prime(s);
    for (int n = 0; n < steps; ++n)
        step(s);

    const double xi_dot = -relative_velocity().dot(normal());
    o.restitution = -xi_dot / approach;
    o.duration = steps * dt - c / k - overlap() / xi_dot - touch;
    o.expected = clamped_collision(contact_oscillator(k, c, m_eff));
    const double beta = c / (2 * m_eff);
    o.modified = clamped_collision(contact_oscillator(k, c, m_eff * (1 - beta * dt)));
    o.momentum_change = (total_momentum(s) - p0).norm();
    o.contact_steps = o.expected.duration / dt;
    o.final_force = s.force[0].template cast<double>().norm();
    o.final_gap = -overlap();
    if constexpr (std::is_same_v<Real, float>) {
        // √N ω_0Δt ε (R_i + R_j)/ξ_max, ξ_max ≈ v_0/ω_0 (file comment).
        const double length = wall ? double(s.radius[0]) : double(s.radius[0] + s.radius[1]);
        const double xi_max = approach / std::sqrt(k / m_eff);
        o.float_noise = std::sqrt(o.contact_steps) * (std::numbers::pi / o.contact_steps) *
                        kFloatEpsilon * length / xi_max;
    }
    return o;
}

Outcome run(Precision p, const DataSet& data_set, double touch, int steps, bool wall) {
    return p == Precision::Float ? run<float>(data_set, touch, steps, wall)
                                 : run<double>(data_set, touch, steps, wall);
}

// ---- head-on: unequal spheres, m_eff = 2/3 kg ----

scenarios::HeadOnOptions head_on_options(const Placement& placement, double zeta,
                                         int steps_per_contact) {
    scenarios::HeadOnOptions o;
    o.offset = placement.offset;
    o.axis = placement.direction;
    o.radius_0 = 0.5;
    o.radius_1 = 0.4;
    o.mass_0 = 1;
    o.mass_1 = 2;
    o.zeta = zeta;
    o.steps_per_contact = steps_per_contact;
    return o;
}

Outcome head_on(const Placement& placement, double zeta, int steps_per_contact) {
    const auto o = head_on_options(placement, zeta, steps_per_contact);
    const DataSet data_set = scenarios::head_on_collision(o);
    // Run to t_0 + 2 t_f: well after separation (ξ(t_f)/|ξ̇_f| = c/k ≪ t_f).
    const int steps = o.steps_before_touch + 2 * o.steps_per_contact;
    return run(placement.precision, data_set,
               scenarios::touch_time(data_set, o.steps_before_touch, o.touch_fraction), steps,
               false);
}

class HeadOnCollision : public ::testing::TestWithParam<Placement> {};

TEST_P(HeadOnCollision, MatchesClampedSolutionAt50StepsPerContact) {
    const Outcome o = head_on(GetParam(), 0.05, 50);
    EXPECT_NEAR(o.expected.restitution, 0.8588, 1e-4);  // ζ = 0.05 (unclamped: 0.8546)
    EXPECT_GT(o.final_gap, 0);
    EXPECT_EQ(o.final_force, 0);
    // Measured −2.1e-4 (e) and −1.74e-3 (t_f), float and double alike.
    EXPECT_LT(std::abs(relative_error(o.restitution, o.expected.restitution)), 2e-3);
    EXPECT_LT(std::abs(relative_error(o.duration, o.expected.duration)), 2e-3);
}

TEST_P(HeadOnCollision, ErrorShrinksWithTheTimeStep) {
    // First order (the half-step damper): each halving of Δt about halves the error.
    double previous_e = 1, previous_t = 1;
    for (const int steps : {50, 100, 200}) {
        const Outcome o = head_on(GetParam(), 0.05, steps);
        const double error_e = std::abs(relative_error(o.restitution, o.expected.restitution));
        const double error_t = std::abs(relative_error(o.duration, o.expected.duration));
        EXPECT_LT(error_e, 0.7 * previous_e) << steps << " steps per contact";
        EXPECT_LT(error_t, 0.7 * previous_t) << steps << " steps per contact";
        previous_e = error_e;
        previous_t = error_t;
    }
    EXPECT_LT(previous_t, 5e-4);  // measured 4.0e-4 at 200 steps
}

TEST_P(HeadOnCollision, RemainingErrorIsSecondOrderAgainstTheHalfStepModel) {
    // Strong damping (ζ = 0.3, e = 0.45): against m_eff(1 − βΔt) second-order errors remain,
    // the Verlet phase error (ω_0Δt)²/24 and the O(Δt²) rest of the half-step model: measured
    // t_f 1.9e-4 / 4.7e-5 / 1.2e-5 and e 1.8e-4 / 4.2e-5 / 1.6e-5 at 50 / 100 / 200 steps.
    // Bound 2 (ω_0Δt)²/24 plus 4× the float noise estimate.
    double previous = 1;
    for (const int steps : {50, 100, 200}) {
        const Outcome o = head_on(GetParam(), 0.3, steps);
        const double w_dt = std::numbers::pi / o.contact_steps;  // ≈ ω_0Δt
        const double bound = 2 * w_dt * w_dt / 24 + 4 * o.float_noise;
        const double error_e = std::abs(relative_error(o.restitution, o.modified.restitution));
        const double error_t = std::abs(relative_error(o.duration, o.modified.duration));
        EXPECT_LT(error_e, bound) << steps;
        EXPECT_LT(error_t, bound) << steps;
        EXPECT_LT(error_t, previous / 3) << steps;  // second order: /4 per halving
        previous = error_t;
    }
}

TEST_P(HeadOnCollision, UndampedCollisionIsElastic) {
    // ζ = 0: e = 1 (velocity Verlet is time-reversible; measured 1e-7 double, 1e-5 float) and
    // t_c = π/ω_0 up to the phase error (ω_0Δt)²/24 = 1.6e-4 at 50 steps.
    const Outcome o = head_on(GetParam(), 0, 50);
    EXPECT_NEAR(o.restitution, 1, 1e-6 + 4 * o.float_noise);
    const double w_dt = std::numbers::pi / o.contact_steps;
    EXPECT_LT(std::abs(relative_error(o.duration, o.expected.duration)), 1.5 * w_dt * w_dt / 24);
}

TEST_P(HeadOnCollision, ConservesMomentum) {
    // Contact forces on i and j are exact negatives (dem_reference.hpp), so only the rounding of
    // the 2N half-kicks v += (Δt/2)(F/m) changes Σ m v: at most ε·m|v| per sphere and kick, i.e.
    // |Δp| ≤ 2 N_c · 2ε Σ m|v| over the N_c contact steps (free flight adds exactly 0).
    const Outcome o = head_on(GetParam(), 0.05, 50);
    const double epsilon =
        GetParam().precision == Precision::Float ? kFloatEpsilon : kDoubleEpsilon;
    EXPECT_LE(o.momentum_change, 2 * (o.contact_steps + 1) * 2 * epsilon * o.momentum_scale);
}

INSTANTIATE_TEST_SUITE_P(Placements, HeadOnCollision, ::testing::ValuesIn(placements()),
                         placement_name);

TEST(HeadOnCollisionPrecision, FloatAtX1000MatchesDouble) {
    // Compensated positions: float agrees with double to 4× the force-noise estimate of the
    // file comment (9e-6 at 50 steps; measured ≤ 1e-5 in e, 1e-6 in t_f), 1000 m from the origin.
    for (const double zeta : {0.0, 0.05, 0.3}) {
        const Outcome f = head_on({"", Precision::Float, {1000, 0, 0}, {1, 0, 0}}, zeta, 50);
        const Outcome d = head_on({"", Precision::Double, {1000, 0, 0}, {1, 0, 0}}, zeta, 50);
        EXPECT_NEAR(f.restitution, d.restitution, 4 * f.float_noise) << "zeta " << zeta;
        EXPECT_NEAR(f.duration / d.duration, 1, 4 * f.float_noise) << "zeta " << zeta;
    }
}

// ---- sphere–wall: m_eff = m = 1 kg ----

Outcome wall_impact(const Placement& placement, double zeta, int steps_per_contact) {
    scenarios::WallImpactOptions o;
    o.offset = placement.offset;
    o.normal = placement.direction;
    o.zeta = zeta;
    o.steps_per_contact = steps_per_contact;
    const DataSet data_set = scenarios::wall_impact(o);
    const int steps = o.steps_before_touch + 2 * o.steps_per_contact;
    return run(placement.precision, data_set,
               scenarios::touch_time(data_set, o.steps_before_touch, o.touch_fraction), steps,
               true);
}

class WallCollision : public ::testing::TestWithParam<Placement> {};

TEST_P(WallCollision, MatchesClampedSolutionAt50StepsPerContact) {
    const Outcome o = wall_impact(GetParam(), 0.05, 50);
    EXPECT_GT(o.final_gap, 0);
    EXPECT_EQ(o.final_force, 0);
    EXPECT_LT(std::abs(relative_error(o.restitution, o.expected.restitution)), 2e-3);
    EXPECT_LT(std::abs(relative_error(o.duration, o.expected.duration)), 2e-3);
}

TEST_P(WallCollision, ErrorShrinksWithTheTimeStep) {
    double previous_e = 1, previous_t = 1;
    for (const int steps : {50, 100, 200}) {
        const Outcome o = wall_impact(GetParam(), 0.05, steps);
        const double error_e = std::abs(relative_error(o.restitution, o.expected.restitution));
        const double error_t = std::abs(relative_error(o.duration, o.expected.duration));
        EXPECT_LT(error_e, 0.7 * previous_e) << steps << " steps per contact";
        EXPECT_LT(error_t, 0.7 * previous_t) << steps << " steps per contact";
        previous_e = error_e;
        previous_t = error_t;
    }
}

TEST_P(WallCollision, RemainingErrorIsSecondOrderAgainstTheHalfStepModel) {
    for (const int steps : {50, 100, 200}) {
        const Outcome o = wall_impact(GetParam(), 0.3, steps);
        const double w_dt = std::numbers::pi / o.contact_steps;
        const double bound = 2 * w_dt * w_dt / 24 + 4 * o.float_noise;
        EXPECT_LT(std::abs(relative_error(o.restitution, o.modified.restitution)), bound);
        EXPECT_LT(std::abs(relative_error(o.duration, o.modified.duration)), bound);
    }
}

INSTANTIATE_TEST_SUITE_P(Placements, WallCollision, ::testing::ValuesIn(placements()),
                         placement_name);

TEST(WallCollisionDropped, GravityKeepsTheTouchTime) {
    // "Dropped": under gravity the scenario still makes first touch at 4.5 Δt with speed v_0
    // (velocity Verlet is exact for a constant force), checked by the overlap sign around it.
    scenarios::WallImpactOptions o;
    o.gravity = 9.81;
    o.offset = {1000, 1000, 0};
    const DataSet data_set = scenarios::wall_impact(o);
    ReferenceSystem<double> s = load_reference<double>(data_set);
    prime(s);
    const auto overlap = [&] {
        return double(s.radius[0]) -
               (s.centre(0) - s.wall_point[0].cast<double>()).dot(s.wall_normal[0].cast<double>());
    };
    for (int n = 0; n < o.steps_before_touch; ++n)
        step(s);
    const double dt = s.dt;
    EXPECT_NEAR(overlap(), -0.5 * dt * o.approach_speed, 1e-3 * dt * o.approach_speed);
    step(s);
    EXPECT_NEAR(overlap(), 0.5 * dt * o.approach_speed, 1e-3 * dt * o.approach_speed);
}

}  // namespace
}  // namespace viper::dem
