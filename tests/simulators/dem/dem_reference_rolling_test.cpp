// dem_reference_rolling_test.cpp — sliding → rolling of a sphere on a floor (docs/physics.md).
//
// Scene (dem_scenarios.hpp sliding_sphere): R = 0.5 m, m = 1 kg, k = 1e5 N/m, μ = 0.3,
// v_0 = 1 m/s, no spin, g = 9.81; Δt = (π/ω_0)/50 ≈ 1.99e-4 s; c_t = 718 N·s/m so the Coulomb
// phase lasts until the slip is μ m g/c_t = 4.1e-3 m/s (t_1 = 0.0967 s ≈ 487 steps, almost
// t_r = 2 v_0/(7 μ g) = 0.0971 s), then the slip halves every step. 1000 steps (≈ 2 t_r).
//
// Double is exact up to rounding: the friction force changes m R v and I ω by equal and opposite
// amounts in every half-kick, so m R v + I ω is conserved by the scheme itself and the final
// speed is 5/7 v_0 to 1e-14 (measured).
//
// Float cannot reach 1e-5 with certainty, and the limit is the float *velocity*, not the
// position. A half-kick v ← v + (Δt/2)(F/m) with the nearly constant Coulomb force rounds to
// the float grid of v (½ ulp = 2^-25 for v in [½, 1)) by nearly the same amount every step, so the
// rounding is systematic, not a random walk. The invariant v + (2/5) ωR then drifts by at most
// 2^-25 + (2/5)·R·½ulp(ω) = 2^-25 + 0.4 · 0.5 · 2^-24 ≈ 4.2e-8 per kick, over the ≈ 975
// slipping kicks 4.1e-5, i.e. 5/7 · 4.1e-5 = 2.9e-5 in the final v: bound 3e-5. Measured: 9.3e-6
// at the origin, 9.7e-6 at (1000, 1000, −1000). The same bound holds at x = 1000 because
// positions are compensated: the overlap that carries the weight, ξ = m g/k = 9.8e-5 m, is
// resolved to ε R = 3e-8 m there, where plain float positions would have a spacing of 6.1e-5 m.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "libcompute/simulators/dem/dem_analytic.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "simulators/dem/dem_scenarios.hpp"

namespace viper::dem {
namespace {

constexpr int kSteps = 1000;

enum class Precision { Float, Double };

struct Placement {
    std::string name;
    Precision precision;
    Double3 offset;  // the floor point
};

// Per step n = 0..kSteps: speed v_x, spin −ω_z R (rolling sense), floor overlap ξ, centre x.
struct Track {
    std::vector<double> speed, spin, overlap, x;
    double dt = 0;
    double equilibrium_overlap = 0;  // m g / k
    SlidingToRolling expected;
};

template <class Real>
Track slide(const Double3& offset) {
    scenarios::SlidingOptions o;
    o.offset = offset;
    const DataSet data_set = scenarios::sliding_sphere(o);
    ReferenceSystem<Real> s = load_reference<Real>(data_set);
    Track track;
    track.dt = s.dt;
    const double g = -double(s.gravity.y());
    const double k = s.pair(0, 0).stiffness;
    track.equilibrium_overlap = double(s.mass[0]) * g / k;
    track.expected = {
        o.speed,           double(s.pair(0, 0).friction),          g, double(s.radius[0]),
        double(s.mass[0]), double(s.pair(0, 0).tangential_damping)};
    const Eigen::Vector3d floor = s.wall_point[0].template cast<double>();
    prime(s);
    for (int n = 0; n <= kSteps; ++n) {
        track.speed.push_back(s.velocity[0].x());
        track.spin.push_back(-double(s.angular_velocity[0].z()) * double(s.radius[0]));
        track.overlap.push_back(double(s.radius[0]) - (s.centre(0).y() - floor.y()));
        track.x.push_back(s.centre(0).x());
        if (n < kSteps)
            step(s);
    }
    return track;
}

Track slide(const Placement& p) {
    return p.precision == Precision::Float ? slide<float>(p.offset) : slide<double>(p.offset);
}

class SlidingToRollingTest : public ::testing::TestWithParam<Placement> {
  protected:
    bool is_float() const { return GetParam().precision == Precision::Float; }
};

TEST_P(SlidingToRollingTest, CoulombPhaseDeceleratesAtMuG) {
    // Halfway through the Coulomb phase: v = v_0 − μ g t, ωR = 5/2 μ g t. Float: each step's two
    // kicks round v and ω by ≤ ½ ulp each (v < 1: 2^-25; ω < 2: 2^-24, times R), so after n steps
    // |δv| ≤ n 2^-24 and |δ(ωR)| ≤ n 2^-24 R; bound n 2^-24 = 1.4e-5 for both (measured 4.4e-6
    // and 6.6e-7 at n = 243). Double: 1e-9 (measured 1.6e-10 at 1000 m, ξ's double resolution).
    const Track t = slide(GetParam());
    const int n = static_cast<int>(t.expected.coulomb_end() / t.dt / 2);
    const double time = n * t.dt;
    const double bound = is_float() ? n * 0x1p-24 : 1e-9;
    EXPECT_NEAR(t.speed[n],
                t.expected.initial_speed - t.expected.friction * t.expected.gravity * time, bound);
    EXPECT_NEAR(t.spin[n], 2.5 * t.expected.friction * t.expected.gravity * time, bound);
}

TEST_P(SlidingToRollingTest, EndsRollingAtFiveSevenths) {
    const Track t = slide(GetParam());
    const double v = t.speed.back(), spin = t.spin.back();
    // Bounds in the file comment: 1e-5 double (measured 1e-14), 3e-5 float (measured 9.7e-6).
    EXPECT_NEAR(v / t.expected.rolling_speed(), 1, is_float() ? 3e-5 : 1e-5);
    // No slip left, ωR = v. Float: the slip stalls once the viscous kick (Δt/2) c_t s/m falls
    // below ½ ulp(v), s ≲ ulp(v) m/(c_t Δt) = 4e-7 (measured 1.2e-7); double: 1e-12.
    EXPECT_NEAR(spin / v, 1, is_float() ? 1e-6 : 1e-12);
    // The slip is gone long before the end: the last 100 steps are pure rolling.
    EXPECT_NEAR(t.speed[kSteps - 100], v, is_float() ? 1e-6 : 1e-12);
}

TEST_P(SlidingToRollingTest, FloorCarriesTheWeightAtTheEquilibriumOverlap) {
    // The sphere starts at ξ = m g/k with F_n = m g and stays there while sliding. Compensated
    // float positions resolve ξ to ε R = 3e-8 m = 3e-4 ξ (the normal damper ζ = 0.3 keeps the
    // rounding-driven oscillation at that level): bound 1e-3 ξ, measured 7.1e-5 ξ at both
    // placements; double 1e-6 ξ, measured 2.5e-12 (origin) and 6.5e-9 (1000 m).
    const Track t = slide(GetParam());
    double worst = 0;
    for (const double xi : t.overlap)
        worst = std::max(worst, std::abs(xi / t.equilibrium_overlap - 1));
    EXPECT_LT(worst, is_float() ? 1e-3 : 1e-6);
}

std::vector<Placement> placements() {
    return {{"FloatAtOrigin", Precision::Float, {0, 0, 0}},
            {"FloatAt1000", Precision::Float, {1000, 1000, -1000}},
            {"DoubleAtOrigin", Precision::Double, {0, 0, 0}},
            {"DoubleAt1000", Precision::Double, {1000, 1000, -1000}}};
}

INSTANTIATE_TEST_SUITE_P(Placements, SlidingToRollingTest, ::testing::ValuesIn(placements()),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(SlidingToRollingPrecision, FloatPathAt1000MatchesDouble) {
    // The distance travelled in 1000 steps (≈ 0.16 m, ≈ 3 float spacings of 1000 per step):
    // float follows double up to its velocity bias, ≤ 3e-5 v_0 over 0.2 s = 6e-6 m, plus the
    // TwoSum rounding N ε (|Δx| + 2^-15) = 1.4e-8 m. Measured 1.1e-6 m.
    const Track f = slide<float>({1000, 1000, -1000});
    const Track d = slide<double>({1000, 1000, -1000});
    EXPECT_GT(d.x.back() - d.x.front(), 0.15);
    EXPECT_NEAR(f.x.back() - f.x.front(), d.x.back() - d.x.front(), 6e-6);
}

}  // namespace
}  // namespace viper::dem
