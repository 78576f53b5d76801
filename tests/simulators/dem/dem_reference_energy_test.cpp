// dem_reference_energy_test.cpp — energy conservation of the undamped elastic gas.
//
// Scene (dem_scenarios.hpp elastic_gas): 27 spheres (R = 0.5 m, m = 1 kg, k = 1e5 N/m,
// c_n = c_t = μ = 0) in a box of six walls, |v| ≤ 2 m/s, gravity 2 m/s²; kinetic energy
// K_0 = 32 J. 10⁴ steps (1.4 s at 50 steps per pair contact; ≈ 70 sphere–sphere and sphere–wall
// collisions, 36% of the steps have a contact). Small, so the sanitizer build stays fast.
//
// Bound (derived). Velocity Verlet conserves a shadow energy; the total energy E = kinetic +
// elastic (½ k ξ²) + gravity (−m g·x) deviates from it by (ω_0Δt)²/8 of the energy held in
// contacts (≤ 5 J here: 2.5e-3 J at ω_0Δt = π/50), and every collision leaves a residual of
// order (ω_0Δt)³ E_collision (≈ 2.5e-4 J for E_collision ≈ 1 J), because the contact force has a
// kink at ξ = 0. Over ≈ 70 collisions that adds up to at most ≈ 1.7e-2 J = 5e-4 K_0 (a random
// walk would give 6e-5 K_0). Bound 1e-3 K_0 at 50 steps per contact (measured 2.8e-4 double,
// 2.2e-4 float), and the (ω_0Δt)³ scaling makes it 1.5e-4 K_0 at 100 steps (measured 2.7e-5
// double, 5.2e-5 float). Float rounding (ε per kick and sphere, random) stays below 1e-5 K_0.
// Origin and x = y = z = 1000 give the same numbers: overlaps come from compensated positions
// (the potential energy, 5.4e4 J there, is computed in double from hi + lo).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "libcompute/simulators/dem/dem_reference.hpp"
#include "simulators/dem/dem_scenarios.hpp"

namespace viper::dem {
namespace {

struct Drift {
    double worst = 0;    // max |E(t) − E(0)| / K_0 over the run
    double final = 0;    // (E(end) − E(0)) / K_0
    double contact = 0;  // largest elastic energy seen (the gas really collides)
};

template <class Real>
Drift run_gas(const Double3& offset, int steps_per_contact) {
    scenarios::ElasticGasOptions o;
    o.offset = offset;
    o.steps_per_contact = steps_per_contact;
    const DataSet data_set = scenarios::elastic_gas(o);
    auto s = load_reference<Real>(data_set);
    prime(s);
    const auto energy = [&] { return kinetic_energy(s) + elastic_energy(s) + potential_energy(s); };
    const double e0 = energy(), k0 = kinetic_energy(s);
    Drift drift;
    for (int n = 1; n <= 10000; ++n) {
        step(s);
        if (n % 8 == 0) {  // sampled: the diagnostics cost a grid search each
            drift.worst = std::max(drift.worst, std::abs(energy() - e0) / k0);
            drift.contact = std::max(drift.contact, elastic_energy(s));
        }
    }
    drift.final = (energy() - e0) / k0;
    return drift;
}

struct Case {
    std::string name;
    bool is_float;
    Double3 offset;
};

class ElasticGas : public ::testing::TestWithParam<Case> {
  protected:
    Drift run(int steps_per_contact) const {
        return GetParam().is_float ? run_gas<float>(GetParam().offset, steps_per_contact)
                                   : run_gas<double>(GetParam().offset, steps_per_contact);
    }
};

TEST_P(ElasticGas, TotalEnergyIsConservedOver10000Steps) {
    const Drift d = run(50);
    EXPECT_GT(d.contact, 1);  // J: collisions happened
    EXPECT_LT(d.worst, 1e-3);
    EXPECT_LT(std::abs(d.final), 1e-3);
}

TEST(ElasticGasConvergence, DriftShrinksWithTheTimeStep) {
    // 100 steps per contact (the run is twice as long in steps, so only two placements).
    EXPECT_LT(run_gas<double>({0, 0, 0}, 100).worst, 1.5e-4);
    EXPECT_LT(run_gas<float>({1000, 1000, 1000}, 100).worst, 1.5e-4);
}

INSTANTIATE_TEST_SUITE_P(Placements, ElasticGas,
                         ::testing::Values(Case{"FloatAtOrigin", true, {0, 0, 0}},
                                           Case{"FloatAt1000", true, {1000, 1000, 1000}},
                                           Case{"DoubleAtOrigin", false, {0, 0, 0}},
                                           Case{"DoubleAt1000", false, {1000, 1000, 1000}}),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace viper::dem
