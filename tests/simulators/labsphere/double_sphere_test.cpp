// Specification: the double-sphere boundary (thesis §7.1) keeps spheres between an inner and an
// outer sphere around the domain centre, with the DEM contact model on each surface.
#include <gtest/gtest.h>

#include <cmath>

#include "labsphere_fixtures.hpp"

namespace viper::labsphere {
namespace {

using testing::device_forces;
using testing::kStiffness;
using testing::reference_forces;

// Centre (1, −2, 0.5), inner radius 2, outer radius 5; spheres of R = 0.5.
DataSets shell_case(const Double3& offset) {
    auto sets = testing::empty_set();
    auto& set = sets.active();
    set_double_sphere_boundary(set, {{1, -2, 0.5}, 2, 5, 0});
    dem::add_sphere(set,
                    {.position = {1 + offset[0], -2 + offset[1], 0.5 + offset[2]}, .radius = 0.5});
    return sets;
}

// As for wedges: float positions of size ~5 put ≲ 1e-6 into ξ, k · 1e-6 = 0.01 N.
constexpr double kForceTolerance = 0.05;

void expect_forces(const Double3& offset, const Eigen::Vector3d& expected) {
    const auto exact = reference_forces<double>(shell_case(offset));
    const auto device = device_forces(shell_case(offset));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(exact.force[c], expected[c], 1e-6) << "component " << c;
        EXPECT_NEAR(device.force[c], expected[c], kForceTolerance) << "component " << c;
    }
}

TEST(DoubleSphere, InnerSurfacePushesOutwards) {
    // |x − c| = 2.3: ξ = 2 + 0.5 − 2.3 = 0.2 along +x.
    expect_forces({2.3, 0, 0}, {0.2 * kStiffness, 0, 0});
}

TEST(DoubleSphere, OuterSurfacePushesInwards) {
    // |x − c| = 4.7: ξ = 4.7 + 0.5 − 5 = 0.2 towards the centre.
    expect_forces({0, 4.7, 0}, {0, -0.2 * kStiffness, 0});
    const double s = 4.6 / std::sqrt(3.0);  // ξ = 0.1 along −(1, 1, 1)/√3
    const double f = 0.1 * kStiffness / std::sqrt(3.0);
    expect_forces({s, s, s}, {-f, -f, -f});
}

TEST(DoubleSphere, NoForceInsideTheShell) {
    expect_forces({3.5, 0, 0}, Eigen::Vector3d::Zero());
    expect_forces({0, 0, -2.5}, Eigen::Vector3d::Zero());  // touching exactly: ξ = 0
}

TEST(DoubleSphere, SpheresThrownAtBothSurfacesStayInsideAndFollowTheReference) {
    // Two spheres bouncing between the surfaces for 1000 steps (several contacts each), with
    // damping and friction. Device and float reference perform the same operations; they
    // drift apart only through the rounding of sqrt and the dot/cross summation order, which
    // stays far below 1e-4 of the 5 m shell over this run.
    const dem::Material material{.density = 1000.f,
                                 .stiffness = 1e6f,
                                 .normal_damping = 200.f,
                                 .tangential_damping = 100.f,
                                 .friction = 0.3f};
    auto sets = testing::empty_set(material);
    auto& set = sets.active();
    set.parameters().set("dt", 2e-4f);
    set_double_sphere_boundary(set, {{0, 0, 0}, 2, 5, 0});
    dem::add_sphere(set, {.position = {3.5, 0, 0}, .velocity = {8, 3, 0}, .radius = 0.5});
    dem::add_sphere(set, {.position = {0, 0, -3.5}, .velocity = {1, 0, 9}, .radius = 0.4});
    auto system = dem::load_reference<float>(set);
    auto objects = load_labsphere<float>(set);
    prime(system, objects);

    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    for (int step = 0; step < 1000; ++step)
        labsphere::step(system, objects);
    simulator.run_iterations(1000);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(dem::kSpheres);
    for (std::size_t i = 0; i < 2; ++i) {
        const auto x = dem::centre(spheres, i);
        const double distance = std::hypot(x[0], x[1], x[2]);
        const double r = spheres.attribute("radius").at<float>(i);
        // Stiff contacts: overlaps stay below 1% of R.
        EXPECT_GT(distance, 2 + r - 0.01 * r);
        EXPECT_LT(distance, 5 - r + 0.01 * r);
        const auto reference = system.centre(i);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(x[c], reference[c], 1e-4) << "sphere " << i << " component " << c;
    }
}

}  // namespace
}  // namespace viper::labsphere
