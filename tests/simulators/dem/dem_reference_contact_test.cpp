// dem_reference_contact_test.cpp — the CPU reference on hand-computed single contacts
// (docs/dem.md "Contact model"), its gather, integrator details (rotation, TwoSum), data set
// round trips and diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "simulators/dem/dem_scenarios.hpp"

namespace viper::dem {
namespace {

using Eigen::Vector3d;

template <class Real>
Vector3d d(const Eigen::Matrix<Real, 3, 1>& v) {
    return v.template cast<double>();
}

// Two spheres touching along x: i = 0 (R 0.5 at x = 0.6875) and j = 1 (R 0.25 at the origin),
// ξ = 0.0625, with velocities and spins made of binary fractions (exact in float), one material.
// Hand-computed in the tests below:
//   n = x̂, v_rel = (−1.25, 0.5, −0.125), ξ̇ = 1.25,
//   R_i ω_i + R_j ω_j = (0.25, 0, 1), (…) × n = (0, 1, 0), v_t = (0, −0.5, −0.125).
DataSet two_spheres(float stiffness, float damping, float tangential, float friction) {
    DataSet data_set("two spheres");
    StepParameters p;
    p.gravity = {0, 0, 0};
    make_dem_data_set(data_set, p);
    add_material(data_set, {1000, stiffness, damping, tangential, friction});
    add_sphere(data_set, {{0.6875, 0, 0}, {-1, 0.5, 0}, {0, 0, 2}, {}, 0.5, 2, 0});
    add_sphere(data_set, {{0, 0, 0}, {0.25, 0, 0.125}, {1, 0, 0}, {}, 0.25, 1, 0});
    return data_set;
}

template <class Real>
class ContactLaw : public ::testing::Test {
  protected:
    // Relative tolerance of one contact evaluation: a few roundings.
    static constexpr double kTolerance = std::is_same_v<Real, float> ? 1e-6 : 1e-14;
};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ContactLaw, Precisions);

TYPED_TEST(ContactLaw, ViscousTangentialForceAndTorque) {
    const DataSet data_set = two_spheres(1000, 10, 5, 0.375);
    const auto s = load_reference<TypeParam>(data_set);
    const auto c = sphere_contact(s, 0, 1);
    ASSERT_TRUE(c.touching());
    EXPECT_NEAR(c.overlap, 0.0625, 1e-7);
    // F_n = k ξ + c ξ̇ = 62.5 + 12.5; c_t|v_t| = 2.58 < μ F_n = 28.1: F_t = −c_t v_t.
    const Vector3d force(75, 2.5, 0.625);
    EXPECT_LT((d(c.force) - force).norm(), this->kTolerance * 75);
    // T_i = −R_i n × F_t = −0.5 x̂ × (0, 2.5, 0.625) = (0, 0.3125, −1.25).
    EXPECT_LT((d(c.torque) - Vector3d(0, 0.3125, -1.25)).norm(), this->kTolerance * 75);
}

TYPED_TEST(ContactLaw, CoulombCapOfTheTangentialForce) {
    // c_t = 100: c_t|v_t| = 51.5 > μ F_n = 0.375 · 75 = 28.125, so |F_t| = μ F_n along −v_t.
    const DataSet data_set = two_spheres(1000, 10, 100, 0.375);
    const auto s = load_reference<TypeParam>(data_set);
    const auto c = sphere_contact(s, 0, 1);
    const Vector3d v_t(0, -0.5, -0.125);
    const Vector3d tangential = -28.125 * v_t.normalized();
    EXPECT_LT((d(c.force) - (Vector3d(75, 0, 0) + tangential)).norm(), this->kTolerance * 75);
    EXPECT_NEAR(Vector3d(d(c.force)).tail<2>().norm(), 28.125, this->kTolerance * 75);
    EXPECT_LT((d(c.torque) - (-0.5 * Vector3d::UnitX().cross(tangential))).norm(),
              this->kTolerance * 75);
}

TYPED_TEST(ContactLaw, NormalForceIsClampedAtZero) {
    // Separating: ξ̇ = −(2 − 0.25) = −1.75, k ξ + c ξ̇ = 62.5 − 175 < 0: no attraction, and with
    // F_n = 0 the Coulomb cap removes the tangential force too.
    DataSet data_set = two_spheres(1000, 100, 5, 0.375);
    data_set.group(kSpheres).attribute("velocity").set(0, Float3{2, 0.5, 0});
    const auto s = load_reference<TypeParam>(data_set);
    const auto c = sphere_contact(s, 0, 1);
    EXPECT_TRUE(c.touching());
    EXPECT_EQ(d(c.force).norm(), 0);
    EXPECT_EQ(d(c.torque).norm(), 0);
}

TYPED_TEST(ContactLaw, NoContactWithoutOverlap) {
    DataSet data_set = two_spheres(1000, 10, 5, 0.375);
    data_set.group(kSpheres).attribute("position").set(0, Float3{0.75, 0, 0});  // ξ = 0
    const auto s = load_reference<TypeParam>(data_set);
    EXPECT_FALSE(sphere_contact(s, 0, 1).touching());
    EXPECT_EQ(d(sphere_contact(s, 0, 1).force).norm(), 0);
}

TYPED_TEST(ContactLaw, PairIsExactlyAntisymmetric) {
    // The gather evaluates each contact twice; IEEE arithmetic makes the two results exact
    // negatives, so Σ F over a pair is exactly 0. The torque on j is −R_j n × F_t (n, F_t of i).
    const DataSet data_set = two_spheres(1000, 10, 5, 0.375);
    const auto s = load_reference<TypeParam>(data_set);
    const auto ij = sphere_contact(s, 0, 1), ji = sphere_contact(s, 1, 0);
    EXPECT_EQ(ij.force, (-ji.force).eval());
    const Vector3d tangential =
        d(ij.force) - d(ij.force).dot(Vector3d::UnitX()) * Vector3d::UnitX();
    EXPECT_LT((d(ji.torque) - (-0.25 * Vector3d::UnitX().cross(tangential))).norm(),
              this->kTolerance * 75);
}

// One sphere (R = 0.5, m = 2) on the floor y = 0 with overlap 1/64, sliding along +x.
DataSet sphere_on_floor(const Float3& velocity, const Float3& angular_velocity) {
    DataSet data_set("floor");
    StepParameters p;
    p.gravity = {0, -8, 0};
    p.external_force = {0.5, 0, 0.25};
    p.dt = 1.0 / 1024;
    make_dem_data_set(data_set, p);
    add_material(data_set, {1000, 1000, 8, 100, 0.25});
    add_wall(data_set, {{0, 0, 0}, {0, 1, 0}, 0});
    add_sphere(data_set, {{0, 0.5 - 1.0 / 64, 0}, {}, {}, {}, 0.5, 2, 0});
    data_set.group(kSpheres).attribute("velocity").set(0, velocity);
    data_set.group(kSpheres).attribute("angular_velocity").set(0, angular_velocity);
    return data_set;
}

TYPED_TEST(ContactLaw, WallContactAndTorqueSign) {
    const DataSet data_set = sphere_on_floor({1, -0.25, 0}, {});
    auto s = load_reference<TypeParam>(data_set);
    const auto c = wall_contact(s, 0, 0);
    ASSERT_TRUE(c.touching());
    // ξ = R − (x − p)·n = 1/64, ξ̇ = 0.25: F_n = 1000/64 + 8 · 0.25 = 17.625;
    // v_t = (1, 0, 0): c_t|v_t| = 100 > μ F_n = 4.40625, so F_t = −4.40625 x̂.
    EXPECT_NEAR(c.overlap, 1.0 / 64, 1e-9);
    EXPECT_LT((d(c.force) - Vector3d(-4.40625, 17.625, 0)).norm(), this->kTolerance * 20);
    // T = −R n × F_t = −0.5 ŷ × (−4.40625 x̂) = −2.203125 ẑ: ω_z < 0, which is rolling towards
    // +x (the contact point velocity v + ω × (−R n) = v − R|ω_z| x̂ decreases).
    EXPECT_LT((d(c.torque) - Vector3d(0, 0, -2.203125)).norm(), this->kTolerance * 20);

    // compute_forces adds m g + F_ext to the single contact.
    compute_forces(s);
    EXPECT_LT((d(s.force[0]) - Vector3d(-4.40625 + 0.5, 17.625 - 16, 0.25)).norm(),
              this->kTolerance * 20);
    // One step spins the sphere up in the rolling sense and reduces the slip v − ωR.
    const double slip_before = d(s.velocity[0]).x() + 0.5 * d(s.angular_velocity[0]).z();
    step(s);
    EXPECT_LT(s.angular_velocity[0].z(), 0);
    const double slip_after = d(s.velocity[0]).x() + 0.5 * d(s.angular_velocity[0]).z();
    EXPECT_LT(slip_after, slip_before);
}

TYPED_TEST(ContactLaw, SpinAloneDrivesTheSphere) {
    // A sphere at rest spinning with ω_z = +2: its contact point slips at v_t = −R ω × n =
    // −0.5 (2 ẑ × ŷ) = +x̂, so friction pushes it along −x and the torque brakes the spin.
    const DataSet data_set = sphere_on_floor({0, 0, 0}, {0, 0, 2});
    const auto s = load_reference<TypeParam>(data_set);
    const auto c = wall_contact(s, 0, 0);
    // F_n = 1000/64 = 15.625, μ F_n = 3.90625 < c_t |v_t| = 100.
    EXPECT_LT((d(c.force) - Vector3d(-3.90625, 15.625, 0)).norm(), this->kTolerance * 20);
    EXPECT_LT((d(c.torque) - Vector3d(0, 0, -1.953125)).norm(), this->kTolerance * 20);
}

TYPED_TEST(ContactLaw, SphereBehindTheWallIsPushedOut) {
    // Centre 0.25 behind the plane: ξ = R + 0.25 = 0.75, the force still points along n.
    DataSet data_set = sphere_on_floor({0, 0, 0}, {});
    data_set.group(kSpheres).attribute("position").set(0, Float3{0, -0.25, 0});
    const auto s = load_reference<TypeParam>(data_set);
    const auto c = wall_contact(s, 0, 0);
    EXPECT_NEAR(c.overlap, 0.75, 1e-9);
    EXPECT_LT((d(c.force) - Vector3d(0, 750, 0)).norm(), this->kTolerance * 750);
}

TYPED_TEST(ContactLaw, IsolatedSphereFeelsGravityAndExternalForce) {
    DataSet data_set = sphere_on_floor({0, 0, 0}, {1, 2, 3});
    data_set.group(kSpheres).attribute("position").set(0, Float3{0, 5, 0});
    auto s = load_reference<TypeParam>(data_set);
    prime(s);
    EXPECT_EQ(d(s.force[0]), Vector3d(0.5, -16, 0.25));  // m g + F_ext, exact
    EXPECT_EQ(d(s.torque[0]), Vector3d::Zero());
}

TEST(ContactLawPairRule, HarmonicMeansAndMinimumFriction) {
    DataSet data_set("pair rule");
    make_dem_data_set(data_set);
    add_material(data_set, {1000, 1000, 4, 6, 0.5});
    add_material(data_set, {2000, 3000, 12, 0, 0.25});
    const auto s = load_reference<double>(data_set);
    ASSERT_EQ(s.material_count, 2u);
    EXPECT_DOUBLE_EQ(s.pair(0, 1).stiffness, 1500);  // 2·1000·3000/4000
    EXPECT_DOUBLE_EQ(s.pair(0, 1).normal_damping, 6);
    EXPECT_EQ(s.pair(0, 1).tangential_damping, 0);  // 0 if either is 0
    EXPECT_EQ(s.pair(0, 1).friction, 0.25);
    EXPECT_EQ(s.pair(1, 0).stiffness, s.pair(0, 1).stiffness);
    // Equal materials give the material's own values.
    EXPECT_EQ(s.pair(0, 0).stiffness, 1000);
    EXPECT_EQ(s.pair(1, 1).normal_damping, 12);
    EXPECT_EQ(s.pair(0, 0).friction, 0.5);
}

// ---- the gather and the neighbour grid ----

template <class Real>
void expect_gather_is_brute_force(const DataSet& data_set) {
    auto s = load_reference<Real>(data_set);
    compute_forces(s);
    std::size_t contacts = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        // Ascending j over all spheres, then the walls, then m g + F_ext: bit for bit.
        typename ReferenceSystem<Real>::Vec3 force = ReferenceSystem<Real>::Vec3::Zero();
        typename ReferenceSystem<Real>::Vec3 torque = ReferenceSystem<Real>::Vec3::Zero();
        for (std::size_t j = 0; j < s.size(); ++j) {
            if (j == i)
                continue;
            const auto c = sphere_contact(s, i, j);
            if (c.touching()) {
                force += c.force;
                torque += c.torque;
                ++contacts;
            }
        }
        for (std::size_t w = 0; w < s.wall_count(); ++w) {
            const auto c = wall_contact(s, i, w);
            if (c.touching()) {
                force += c.force;
                torque += c.torque;
                ++contacts;
            }
        }
        force += s.mass[i] * s.gravity + s.external_force;
        ASSERT_EQ(s.force[i], force) << "sphere " << i;
        ASSERT_EQ(s.torque[i], torque) << "sphere " << i;
    }
    EXPECT_GT(contacts, s.size() / 2);  // the scene really has contacts
}

TEST(ReferenceGather, GridFindsEveryContactInAscendingOrder) {
    // 400 spheres (brute force is O(n²)); polydisperse, so the grid cell is the largest diameter.
    scenarios::SceneOptions o;
    o.count = 400;
    o.offset = {1000, 0, -1000};
    const DataSet random = scenarios::polydisperse_scene(o);
    expect_gather_is_brute_force<float>(random);
    expect_gather_is_brute_force<double>(random);
    o.count = 256;
    const DataSet walls = scenarios::wall_contact_scene(o);
    expect_gather_is_brute_force<float>(walls);
    expect_gather_is_brute_force<double>(walls);
}

TEST(ReferenceGather, RepeatsBitForBit) {
    scenarios::SceneOptions o;
    o.count = 300;
    const DataSet data_set = scenarios::dense_lattice_scene(o);
    auto a = load_reference<float>(data_set), b = load_reference<float>(data_set);
    prime(a);
    prime(b);
    for (int n = 0; n < 5; ++n) {
        step(a);
        step(b);
    }
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.position_low, b.position_low);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.angular_velocity, b.angular_velocity);
}

// ---- integrator details ----

TYPED_TEST(ContactLaw, OrientationFollowsTheAngularVelocity) {
    // Free sphere: one step rotates q by |ω|Δt about ω/|ω| (Hamilton product Δq ⊗ q).
    DataSet data_set("spin");
    StepParameters p;
    p.gravity = {0, 0, 0};
    p.dt = 0.01;
    make_dem_data_set(data_set, p);
    add_material(data_set, {});
    const Quaternion q0{0.5f, -0.5f, 0.5f, 0.5f};
    add_sphere(data_set, {{0, 0, 0}, {}, {3, -1, 2}, q0, 0.5, 1, 0});
    add_sphere(data_set, {{5, 0, 0}, {}, {}, q0, 0.5, 1, 0});  // ω = 0: q unchanged
    auto s = load_reference<TypeParam>(data_set);
    prime(s);
    step(s);
    const Vector3d omega(3, -1, 2);
    const Eigen::Quaterniond expected =
        Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * double(s.dt), omega.normalized())) *
        Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
    EXPECT_LT((s.orientation[0].template cast<double>().coeffs() - expected.coeffs()).norm(),
              10 * this->kTolerance);
    EXPECT_NEAR(s.orientation[0].norm(), 1, 10 * this->kTolerance);
    EXPECT_EQ(s.orientation[1].coeffs(),
              load_reference<TypeParam>(data_set).orientation[1].coeffs());
}

TEST(CompensatedPositions, TwoSumAccumulatesIncrementsBelowTheFloatSpacing) {
    // At x = 1000 the float spacing is 6.1e-5 m; a step moves 1e-3 m/s · 2^-10 s ≈ 1e-6 m. Plain
    // float positions would not move at all; the compensated pair advances by the exact sum of the
    // rounded increments: after 4096 steps within 4096 · ε · |Δx| of the double reference.
    DataSet data_set("creep");
    StepParameters p;
    p.gravity = {0, 0, 0};
    p.dt = 1.0 / 1024;
    make_dem_data_set(data_set, p);
    add_material(data_set, {});
    add_sphere(data_set, {{1000, -1000, 0.5}, {1e-3, -3e-4, 0}, {}, {}, 0.5, 1, 0});
    auto f = load_reference<float>(data_set);
    auto r = load_reference<double>(data_set);
    prime(f);
    prime(r);
    for (int n = 0; n < 4096; ++n) {
        step(f);
        step(r);
    }
    const double moved = (r.centre(0) - Vector3d(1000, -1000, 0.5)).norm();
    EXPECT_NEAR(moved, 4 * std::hypot(1e-3, 3e-4), 1e-9);  // 4 s
    // Each TwoSum step rounds y = Δx + lo (|lo| ≤ half the spacing 2^-15) and Δx = Δt v itself:
    // at most ε (|Δx| + 2^-15) per step and component.
    const double bound = 4096 * 0x1p-24 * (1e-3 / 1024 + 0x1p-15) * std::sqrt(2.0);
    EXPECT_LT((f.centre(0) - r.centre(0)).norm(), bound);
    EXPECT_NE(f.position[0].x(), 1000.0f);  // hi has moved by a few float spacings
}

TEST(FreeFlight, GravityGivesTheExactParabola) {
    // Velocity Verlet is exact for a constant force: x = x_0 + v_0 t + g t²/2.
    DataSet data_set("parabola");
    StepParameters p;
    p.gravity = {0, -9.81, 0};
    p.dt = 1e-3;
    make_dem_data_set(data_set, p);
    add_material(data_set, {});
    add_sphere(data_set, {{0.25, 2, 0}, {1, 3, 0}, {}, {}, 0.5, 1, 0});
    auto s = load_reference<double>(data_set);
    prime(s);
    for (int n = 0; n < 500; ++n)
        step(s);
    const double t = 500 * double(s.dt);
    const double g = s.gravity.y();
    EXPECT_NEAR(s.centre(0).x(), 0.25 + 1 * t, 1e-12);
    EXPECT_NEAR(s.centre(0).y(), 2 + 3 * t + 0.5 * g * t * t, 1e-12);
    EXPECT_NEAR(s.velocity[0].y(), 3 + g * t, 1e-12);
}

// ---- data set round trips ----

TEST(ReferenceDataSet, FloatRoundTripIsExact) {
    scenarios::SceneOptions o;
    o.count = 200;
    o.offset = {1000, 1000, 1000};
    DataSet data_set = scenarios::random_scene(o);
    const DataSet copy = data_set.deep_copy("copy");
    auto s = load_reference<float>(data_set);
    prime(s);  // sets force and torque
    data_set.clear_dirty();
    store_reference(s, data_set);
    const auto& a = data_set.group(kSpheres);
    const auto& b = copy.group(kSpheres);
    for (const char* name : {"position", "position_low", "velocity", "angular_velocity"}) {
        for (std::size_t i = 0; i < a.size(); ++i)
            ASSERT_EQ(a.attribute(name).at<Float3>(i), b.attribute(name).at<Float3>(i)) << name;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.attribute("orientation").at<Quaternion>(i),
                  b.attribute("orientation").at<Quaternion>(i));
        ASSERT_EQ(a.attribute("radius").at<float>(i), b.attribute("radius").at<float>(i));
        ASSERT_EQ(a.attribute("mass").at<float>(i), b.attribute("mass").at<float>(i));
        ASSERT_EQ(a.attribute("material").at<std::uint32_t>(i),
                  b.attribute("material").at<std::uint32_t>(i));
        const auto& f = a.attribute("force").at<Float3>(i);
        ASSERT_EQ(Vector3d(f.x, f.y, f.z), s.force[i].cast<double>());
    }
    EXPECT_EQ(a.attribute("position").dirty().count(), a.size());
}

TEST(ReferenceDataSet, DoubleStoreSplitsPositions) {
    DataSet data_set = scenarios::head_on_collision({.offset = {1000, 0, 0}});
    auto s = load_reference<double>(data_set);
    s.position[0].x() = 1000.1234567890123;
    store_reference(s, data_set);
    EXPECT_NEAR(centre(data_set.group(kSpheres), 0)[0], 1000.1234567890123, 1e-11);
    EXPECT_EQ(data_set.group(kSpheres).attribute("position").at<Float3>(0).x, 1000.1234567890123f);
}

TEST(ReferenceDataSet, ErrorsNameTheProblem) {
    DataSet data_set = scenarios::head_on_collision();
    EXPECT_THROW(load_reference<float>(data_set, "grains"), Error);
    auto s = load_reference<float>(data_set);
    s.radius.pop_back();
    EXPECT_THROW(store_reference(s, data_set), Error);
}

TEST(DemData, AddSphereKeepsTheLowPart) {
    // docs/dem.md: the centre is position + position_low. add_sphere must keep the low part of a
    // centre that float cannot hold (here 1.25e-6 above the float 1000.5003). Guards a GCC 12.2
    // -O3 miscompile: when split() is inlined into add_sphere (no -fPIC, or LTO) the SLP
    // vectorizer folds double(float(x)) to x and position_low comes out 0.
    DataSet data_set("low part");
    make_dem_data_set(data_set);
    add_material(data_set, {});
    add_sphere(data_set, {{1000.5003064274787, -1000.0000001, 0.1}, {}, {}, {}, 0.5, 1, 0});
    const auto x = centre(data_set.group(kSpheres), 0);
    EXPECT_NEAR(x[0], 1000.5003064274787, 1e-11);
    EXPECT_NEAR(x[1], -1000.0000001, 1e-11);
}

// ---- diagnostics ----

TEST(ReferenceDiagnostics, EnergiesMomentaAndOverlap) {
    // two_spheres: ξ = 0.0625 (pair, k = 1000), no walls; add a floor touching sphere 0 by 0.125.
    DataSet data_set = two_spheres(1000, 10, 5, 0.375);
    data_set.parameters().set("gravity", Float3{0, -10, 0});
    add_wall(data_set, {{0, -0.375, 0}, {0, 1, 0}, 0});
    const auto s = load_reference<double>(data_set);
    // ½ m v² + ½ (2/5 m R²) ω²: sphere 0 (m 2, R 0.5, I 0.2): 1.25 + 0.4; sphere 1 (m 1,
    // R 0.25, I 0.025): 0.0390625 + 0.0125.
    EXPECT_NEAR(kinetic_energy(s), 1.25 + 0.4 + 0.0390625 + 0.0125, 1e-12);
    EXPECT_NEAR(potential_energy(s), 0, 1e-12);  // both centres at y = 0
    // ½ k ξ²: pair 0.5·1000·0.0625² = 1.953125; sphere 0 on the floor: ξ = 0.5 − 0.375 = 0.125,
    // 7.8125; sphere 1 (R 0.25) just touches (ξ = −0.125: no).
    EXPECT_NEAR(elastic_energy(s), 1.953125 + 7.8125, 1e-9);
    EXPECT_NEAR(max_overlap_ratio(s), 0.25, 1e-9);  // floor: 0.125 / 0.5; pair: 0.0625 / 0.25
    EXPECT_LT((total_momentum(s) - Vector3d(-1.75, 1, 0.125)).norm(), 1e-12);
    // Σ m x × v + I ω: sphere 0: 2 (0.6875 x̂) × (−1, 0.5, 0) = (0, 0, 0.6875), I ω = 0.2 (0,0,2);
    // sphere 1 at the origin: I ω = 0.025 (1, 0, 0).
    EXPECT_LT((total_angular_momentum(s) - Vector3d(0.025, 0, 0.6875 + 0.4)).norm(), 1e-12);
}

}  // namespace
}  // namespace viper::dem
