// dem_reference_precision_test.cpp — the float reference against the double reference on
// scenes with many contacts, after 1, 10 and 100 steps (and the primed forces).
//
// Tolerances: scenarios::float_error_bounds (dem_scenarios.hpp), derived from each scene's own
// parameters: a contact's force error F_ε = 2 k_max ε L from the overlap error of compensated
// positions (ε = 2^-24, L = 2 R_max or a tilted wall's lever), z = 12 contacts per sphere, grown
// linearly over the steps (≤ 100 steps ≈ 2 contact durations: no new collisions, no chaotic
// amplification). Measured/bound ratios (origin and x = y = z = 1000 alike): primed forces
// 0.03–0.16; after 1 step ≤ 0.095; after 10 steps ≤ 0.018; after 100 steps ≤ 0.002 (the linear
// growth is a worst case; the errors of many contacts partly cancel). Positions agree to 5e-12 m
// after 1 step and 1.5e-9 m after 100, against a float spacing of 6.1e-5 m at 1000 and
// overlaps of ~2e-5 m. A sign error in a torque would exceed the 100-step bound ~100×
// (estimate: ~0.25 m/s in ωR against a bound of 2e-3 m/s).
//
// Sizes keep the sanitizer build fast: 1000 spheres for the random and dense scenes (both
// offsets), 500 for the polydisperse and wall scenes (the release build runs all in ≈ 0.5 s).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "libcompute/simulators/dem/dem_reference.hpp"
#include "simulators/dem/dem_scenarios.hpp"

namespace viper::dem {
namespace {

// Largest |float − double| over the spheres.
struct Errors {
    double position = 0, velocity = 0, spin = 0, force = 0, torque = 0;
};

Errors difference(const ReferenceSystem<float>& f, const ReferenceSystem<double>& d) {
    Errors e;
    for (std::size_t i = 0; i < d.size(); ++i) {
        e.position = std::max(e.position, (f.centre(i) - d.centre(i)).norm());
        e.velocity = std::max(e.velocity, (f.velocity[i].cast<double>() - d.velocity[i]).norm());
        e.spin =
            std::max(e.spin, (f.angular_velocity[i].cast<double>() - d.angular_velocity[i]).norm() *
                                 d.radius[i]);
        e.force = std::max(e.force, (f.force[i].cast<double>() - d.force[i]).norm());
        e.torque = std::max(e.torque, (f.torque[i].cast<double>() - d.torque[i]).norm());
    }
    return e;
}

class FloatAgainstDouble : public ::testing::TestWithParam<scenarios::NamedScene> {};

TEST_P(FloatAgainstDouble, StaysWithinTheDerivedBounds) {
    const DataSet data_set = scenarios::build(GetParam());
    auto f = load_reference<float>(data_set);
    auto d = load_reference<double>(data_set);
    ASSERT_GT(f.size(), GetParam().count / 2);  // the lattice rounds to 4 n³ spheres
    prime(f);
    prime(d);
    EXPECT_GT(max_overlap_ratio(d), 1e-4);  // the scene starts with contacts
    int done = 0;
    for (const int steps : {0, 1, 10, 100}) {
        for (; done < steps; ++done) {
            step(f);
            step(d);
        }
        const Errors e = difference(f, d);
        const auto bound = scenarios::float_error_bounds(data_set, steps);
        if (steps > 0) {
            EXPECT_LT(e.position, bound.position) << steps << " steps";
            EXPECT_LT(e.velocity, bound.velocity) << steps << " steps";
            EXPECT_LT(e.spin, bound.velocity) << steps << " steps";
        }
        EXPECT_LT(e.force, bound.force) << steps << " steps";
        EXPECT_LT(e.torque, bound.torque) << steps << " steps";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, FloatAgainstDouble,
                         ::testing::ValuesIn(scenarios::verification_scenes()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace viper::dem
