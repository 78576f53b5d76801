// Specification: the OpenCL DEM kernels (DemSimulator on the test device) reproduce the CPU
// reference — the float reference closely, the double reference within the derived float32
// error bounds — on random, dense-lattice, polydisperse and wall-contact scenes with a
// thousand-odd spheres, near the origin and near x = 1000, after 0 (primed forces), 1, 10 and
// 100 steps.
//
// Tolerances (scenarios::float_error_bounds, derived in dem_scenarios.hpp from each scene's k,
// masses, radii and dt: the force error of one contact from the overlap rounding of compensated
// positions, 12 contacts per sphere, linear growth over the steps):
// - against the double reference: 1 × the bound (a float implementation can be no closer than
//   float rounding allows; the float reference itself measures 0.002–0.16 of it);
// - against the float reference: 0.25 × the bound. Both evaluate the same expressions in the
//   same order in float (ascending neighbours, then walls, then gravity) with fma contraction
//   off, so they differ only where PoCL's length/sqrt/sin/cos round differently from the C++
//   library (≤ 1-2 ulp each): a quarter of the full float-vs-double budget is ample, and a sign
//   or index error anywhere would exceed it by orders of magnitude.
// - orientations (unit quaternions): 3e-5 per component after 100 steps = 100 steps × ~4
//   roundings of 2^-24 × the renormalisation, against the double reference; 1e-5 against float.
// Measured on PoCL (kernel vs float reference, share of the full bound): forces 0.08 at 0 steps,
// 2e-4 after 100; velocities 0.02 after 1 step; positions 1e-3 after 100 steps (8e-10 m);
// orientations 5.7e-6 after 100 steps.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "libcompute/simulators/dem/dem_reference.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "simulators/dem/dem_scenarios.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

struct Errors {
    double position = 0, velocity = 0, spin = 0, force = 0, torque = 0, orientation = 0;
};

// Largest |device − reference| over the spheres (device state copied to the host first).
template <class Real>
Errors difference(const ObjectGroup& spheres, const ReferenceSystem<Real>& reference) {
    Errors e;
    const auto& velocity = spheres.attribute("velocity");
    const auto& angular = spheres.attribute("angular_velocity");
    const auto& force = spheres.attribute("force");
    const auto& torque = spheres.attribute("torque");
    const auto& orientation = spheres.attribute("orientation");
    auto vec = [](const Float3& v) { return Eigen::Vector3d(v.x, v.y, v.z); };
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const auto c = centre(spheres, i);
        e.position =
            std::max(e.position, (Eigen::Vector3d(c[0], c[1], c[2]) - reference.centre(i)).norm());
        e.velocity = std::max(
            e.velocity,
            (vec(velocity.at<Float3>(i)) - reference.velocity[i].template cast<double>()).norm());
        e.spin = std::max(e.spin, (vec(angular.at<Float3>(i)) -
                                   reference.angular_velocity[i].template cast<double>())
                                          .norm() *
                                      double(reference.radius[i]));
        e.force = std::max(
            e.force,
            (vec(force.at<Float3>(i)) - reference.force[i].template cast<double>()).norm());
        e.torque = std::max(
            e.torque,
            (vec(torque.at<Float3>(i)) - reference.torque[i].template cast<double>()).norm());
        const auto& q = orientation.at<Quaternion>(i);
        const auto& r = reference.orientation[i];
        e.orientation =
            std::max({e.orientation, std::abs(q.x - double(r.x())), std::abs(q.y - double(r.y())),
                      std::abs(q.z - double(r.z())), std::abs(q.w - double(r.w()))});
    }
    return e;
}

void expect_within(const Errors& e, const scenarios::FloatErrorBounds& bound, double share,
                   double orientation_bound, int steps, const char* against) {
    SCOPED_TRACE(std::string(against) + " reference after " + std::to_string(steps) + " steps");
    if (steps > 0) {
        EXPECT_LT(e.position, share * bound.position);
        EXPECT_LT(e.velocity, share * bound.velocity);
        EXPECT_LT(e.spin, share * bound.velocity);
        EXPECT_LT(e.orientation, orientation_bound);
    }
    EXPECT_LT(e.force, share * bound.force);
    EXPECT_LT(e.torque, share * bound.torque);
}

class KernelAgainstReference : public ::testing::TestWithParam<scenarios::NamedScene> {};

TEST_P(KernelAgainstReference, MatchesFloatAndDoubleWithinTheDerivedBounds) {
    DataSet data_set = scenarios::build(GetParam());
    auto f = load_reference<float>(data_set);
    auto d = load_reference<double>(data_set);
    prime(f);
    prime(d);
    ASSERT_GT(max_overlap_ratio(d), 1e-4) << "the scene must start with contacts";

    DataSets sets;
    sets.add(std::move(data_set));
    DemSimulator simulator(testing::test_context(), std::move(sets));
    int done = 0;
    for (const int steps : {0, 1, 10, 100}) {
        simulator.run_iterations(static_cast<std::uint64_t>(steps - done));
        for (; done < steps; ++done) {
            step(f);
            step(d);
        }
        simulator.copy_to_host();
        const auto& spheres = simulator.data_sets().active().group(kSpheres);
        ASSERT_EQ(spheres.size(), d.size());
        const auto bound = scenarios::float_error_bounds(simulator.data_sets().active(), steps);
        expect_within(difference(spheres, f), bound, 0.25, 1e-5, steps, "float");
        expect_within(difference(spheres, d), bound, 1.0, 3e-5, steps, "double");
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, KernelAgainstReference,
                         ::testing::ValuesIn(scenarios::verification_scenes()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace viper::dem
