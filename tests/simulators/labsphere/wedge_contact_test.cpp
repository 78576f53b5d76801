// Specification: a sphere touching a wedge (thesis §7.1) feels the DEM contact force of the
// nearest point of the triangle — the face along the plane normal, an edge perpendicular to it,
// a corner from the corner — from either side of the plane, and nothing farther than R away.
// Every case is checked against a hand-computed force, the CPU reference and the device.
#include <gtest/gtest.h>

#include <cmath>

#include "labsphere_fixtures.hpp"

namespace viper::labsphere {
namespace {

using testing::device_forces;
using testing::kStiffness;
using testing::reference_forces;

// The wedge of every case: a = origin, b = 4 x, c = 4 y, so n_p = +z; the sphere has R = 1.
DataSets wedge_case(const Double3& centre, const Double3& velocity = {},
                    const Double3& angular_velocity = {},
                    const dem::Material& material = {.density = 1000.f, .stiffness = kStiffness}) {
    auto sets = testing::empty_set(material);
    auto& set = sets.active();
    add_wedge(set, {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, 0});
    dem::add_sphere(set, {.position = centre,
                          .velocity = velocity,
                          .angular_velocity = angular_velocity,
                          .radius = 1.0});
    return sets;
}

// A resting sphere: F = k ξ n with ξ = R − |x − q|, n = (x − q)/|x − q|, q the closest point.
Eigen::Vector3d hand_force(const Eigen::Vector3d& centre, const Eigen::Vector3d& closest) {
    const Eigen::Vector3d d = centre - closest;
    return double(kStiffness) * (1.0 - d.norm()) * d.normalized();
}

// Device and float reference see float positions: ξ is off by a few ulp of |x| ~ 4
// (≈ 1e-6), i.e. k · 1e-6 = 0.01 N of forces up to 1e4 N. 0.05 N leaves a margin.
constexpr double kForceTolerance = 0.05;

void expect_forces(const Double3& centre, const Eigen::Vector3d& expected) {
    const auto sets = wedge_case(centre);
    const auto exact = reference_forces<double>(sets);
    const auto single = reference_forces<float>(sets);
    const auto device = device_forces(wedge_case(centre));
    for (int c = 0; c < 3; ++c) {
        // Double reference against the hand value: only double rounding.
        EXPECT_NEAR(exact.force[c], expected[c], 1e-9 * kStiffness) << "component " << c;
        EXPECT_NEAR(single.force[c], expected[c], kForceTolerance) << "component " << c;
        EXPECT_NEAR(device.force[c], expected[c], kForceTolerance) << "component " << c;
        // Static contact, no slip: no torque.
        EXPECT_EQ(device.torque[c], 0.0);
    }
}

TEST(WedgeContact, NoContactFartherFromThePlaneThanTheRadius) {
    expect_forces({1, 1, 1.5}, Eigen::Vector3d::Zero());
    expect_forces({1, 1, -1.0}, Eigen::Vector3d::Zero());  // |h| = R exactly: no overlap
}

TEST(WedgeContact, NoContactBesideTheTriangle) {
    // Close to the plane (h = 0.5) but 2 from the nearest edge.
    expect_forces({3, 3, 0.5}, Eigen::Vector3d::Zero());
    expect_forces({-2, 1, 0.2}, Eigen::Vector3d::Zero());
}

TEST(WedgeContact, FaceContactPushesAlongThePlaneNormal) {
    // h = 0.5 above the inside: ξ = 0.5, F = 5000 N along +z.
    expect_forces({1, 1, 0.5}, {0, 0, 0.5 * kStiffness});
}

TEST(WedgeContact, FromBehindThePlaneTheFacePushesBack) {
    // Two-sided: h = −0.25 gives ξ = 0.75 along −z.
    expect_forces({1, 1, -0.25}, {0, 0, -0.75 * kStiffness});
}

TEST(WedgeContact, EdgeAbPushesFromTheClosestPointPerpendicularToTheEdge) {
    // Projection (2, −0.6) is outside beyond ab (y = 0): closest point (2, 0, 0).
    const Eigen::Vector3d x(2, -0.6, 0.2);
    const Eigen::Vector3d expected = hand_force(x, {2, 0, 0});
    EXPECT_NEAR(expected.x(), 0.0, 1e-12);  // perpendicular to ab = x axis
    expect_forces({2, -0.6, 0.2}, expected);
}

TEST(WedgeContact, EdgeBc) {
    // Beyond the hypotenuse x + y = 4: closest point (2, 2, 0).
    expect_forces({2.5, 2.5, 0.3}, hand_force({2.5, 2.5, 0.3}, {2, 2, 0}));
}

TEST(WedgeContact, EdgeCa) {
    // Beyond x = 0: closest point (0, 2, 0).
    expect_forces({-0.5, 2, 0.3}, hand_force({-0.5, 2, 0.3}, {0, 2, 0}));
}

TEST(WedgeContact, EdgeFromBehindThePlane) {
    expect_forces({2, -0.6, -0.2}, hand_force({2, -0.6, -0.2}, {2, 0, 0}));
}

TEST(WedgeContact, VertexGivesAFiniteForceFromTheCorner) {
    // §7.1 excludes corners by layout; here the closest point is the corner itself.
    expect_forces({-0.5, -0.5, 0.3}, hand_force({-0.5, -0.5, 0.3}, {0, 0, 0}));
    expect_forces({4.5, -0.3, 0.2}, hand_force({4.5, -0.3, 0.2}, {4, 0, 0}));
    expect_forces({-0.3, 4.4, -0.1}, hand_force({-0.3, 4.4, -0.1}, {0, 4, 0}));
}

TEST(WedgeContact, CentreAboveAnEdgeMeetsTheFaceAndEdgeCasesContinuously) {
    // Projection exactly on ab: counted as inside (face), which equals the edge formula here.
    expect_forces({2, 0, 0.5}, {0, 0, 0.5 * kStiffness});
    EXPECT_NEAR(hand_force({2, 0, 0.5}, {2, 0, 0}).z(), 0.5 * kStiffness, 1e-9);
}

TEST(WedgeContact, CentreExactlyOnAnEdgeInThePlaneIsFinite) {
    // h = 0 and the centre on ab: the face contact with ξ = R along +n_p (documented choice),
    // finite — a NaN normal would come from normalising x − q = 0.
    expect_forces({2, 0, 0}, {0, 0, kStiffness});
    expect_forces({0, 0, 0}, {0, 0, kStiffness});  // on a corner
}

TEST(WedgeContact, MovingSphereUsesTheDemContactModel) {
    // Damping and friction: the wedge is a surface at rest, as a wall, with slip from v and ω.
    // Hand value for the face: v = (0.3, 0, −2), ω = (0, 1, 0), R = 1, n = +z, ξ = 0.5:
    //   F_n = k ξ + c_n ξ̇ = 1e4 · 0.5 + 50 · 2 = 5100; v_t = (0.3, 0, 0) − R ω × n = (−0.7, 0, 0)
    //   F_t = −min(c_t |v_t|, μ F_n) v_t/|v_t| = +min(40 · 0.7, 0.5 · 5100) x̂ = (28, 0, 0)
    //   T = −R n × F_t = −(0, 28, 0).
    const dem::Material material{.density = 1000.f,
                                 .stiffness = kStiffness,
                                 .normal_damping = 50.f,
                                 .tangential_damping = 40.f,
                                 .friction = 0.5f};
    const Double3 x{1, 1, 0.5}, v{0.3, 0, -2}, w{0, 1, 0};
    const auto exact = reference_forces<double>(wedge_case(x, v, w, material));
    const auto device = device_forces(wedge_case(x, v, w, material));
    const Eigen::Vector3d force(28, 0, 5100), torque(0, -28, 0);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(exact.force[c], force[c], 1e-6);
        EXPECT_NEAR(exact.torque[c], torque[c], 1e-6);
        EXPECT_NEAR(device.force[c], force[c], kForceTolerance);
        EXPECT_NEAR(device.torque[c], torque[c], kForceTolerance);
    }
    // An edge contact with slip: device against the float reference, same operations.
    const Double3 xe{2, -0.6, 0.2}, ve{0.5, 1, -0.5}, we{0.3, -2, 1};
    const auto single = reference_forces<float>(wedge_case(xe, ve, we, material));
    const auto edge = device_forces(wedge_case(xe, ve, we, material));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(edge.force[c], single.force[c], kForceTolerance);
        EXPECT_NEAR(edge.torque[c], single.torque[c], kForceTolerance);
    }
    EXPECT_GT(edge.force.norm(), 100.0);  // it is a real contact
}

TEST(WedgeContact, DegenerateWedgeIsRefused) {
    auto sets = testing::empty_set();
    EXPECT_THROW(add_wedge(sets.active(), {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, 0}), Error);
    EXPECT_THROW(add_wedge(sets.active(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3}), Error);
}

}  // namespace
}  // namespace viper::labsphere
