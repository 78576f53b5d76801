// Specification: a sink (thesis §7.1) attracts spheres within its range with a force
// ∝ 1/d², captures a sphere whose centre enters it — position set to the sink's centre,
// v = ω = 0 — for good, and its count of captured spheres is read from the device alone.
// Captured spheres sharing one centre exert no forces on each other (no NaN).
#include <gtest/gtest.h>

#include <cmath>

#include "labsphere_fixtures.hpp"
#include "libcompute/simulators/labsphere/labsphere.hpp"

namespace viper::labsphere {
namespace {

using testing::device_forces;
using testing::reference_forces;

constexpr double kStrength = 2.0;  // N·m²
constexpr double kRange = 4.0;
constexpr double kCaptureRadius = 0.5;
const Double3 kSinkCentre{1, 2, 3};

void expect_zero(const Float3& v) {
    EXPECT_EQ(v.x, 0.f);
    EXPECT_EQ(v.y, 0.f);
    EXPECT_EQ(v.z, 0.f);
}

DataSets sink_case(const std::vector<Double3>& offsets, double sphere_radius = 0.2) {
    auto sets = testing::empty_set();
    auto& set = sets.active();
    for (const auto& offset : offsets)
        dem::add_sphere(set, {.position = {kSinkCentre[0] + offset[0], kSinkCentre[1] + offset[1],
                                           kSinkCentre[2] + offset[2]},
                              .radius = sphere_radius});
    add_sink(set, {kSinkCentre, kCaptureRadius, kStrength, kRange});
    return sets;
}

TEST(Sink, AttractionFollowsTheInverseSquareWithinTheRange) {
    // |F| d² = strength, directed at the centre. Float: d, d³ and the division carry a few ulp
    // (relative 1e-6); 1e-5 relative leaves a margin.
    for (const double d : {0.6, 1.0, 1.7, 2.5, 3.9}) {
        const Eigen::Vector3d direction = Eigen::Vector3d(2, -1, 2) / 3.0;  // unit
        const Eigen::Vector3d offset = d * direction;
        const auto sets = sink_case({{offset.x(), offset.y(), offset.z()}});
        const auto exact = reference_forces<double>(sets);
        const auto device = device_forces(sink_case({{offset.x(), offset.y(), offset.z()}}));
        const Eigen::Vector3d expected = -kStrength / (d * d) * direction;
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(exact.force[c], expected[c], 1e-9) << "d = " << d;
            EXPECT_NEAR(device.force[c], expected[c], 1e-5 * expected.norm()) << "d = " << d;
        }
        EXPECT_NEAR(device.force.norm() * d * d, kStrength, 1e-5 * kStrength) << "d = " << d;
    }
}

TEST(Sink, NoAttractionOutsideTheRange) {
    for (const double d : {4.0, 4.01, 7.0, 100.0}) {
        const auto device = device_forces(sink_case({{0, d, 0}}));
        EXPECT_EQ(device.force, Eigen::Vector3d::Zero()) << "d = " << d;
        EXPECT_EQ(reference_forces<double>(sink_case({{0, d, 0}})).force, Eigen::Vector3d::Zero());
    }
}

TEST(Sink, CaptureSetsTheCentreAndStopsTheSphere) {
    auto sets = sink_case({{0.3, -0.2, 0.1}, {0, 2, 0}});
    auto& spheres = sets.active().group(dem::kSpheres);
    spheres.attribute("velocity").set(0, Float3{1, 2, 3});
    spheres.attribute("angular_velocity").set(0, Float3{4, 5, 6});
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    ASSERT_NE(simulator.labsphere(), nullptr);
    // The count comes from the device counter alone.
    EXPECT_EQ(simulator.labsphere()->captured_counts(), std::vector<std::uint32_t>{1});
    simulator.copy_to_host();
    const auto& set = simulator.data_sets().active();
    const auto& group = set.group(dem::kSpheres);
    EXPECT_EQ(group.attribute(kCaptured).at<std::uint32_t>(0), 1u);
    EXPECT_EQ(group.attribute(kCaptured).at<std::uint32_t>(1), 0u);
    const auto x = dem::centre(group, 0);
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(x[c], double(float(kSinkCentre[c])));
    const auto v = group.attribute("velocity").at<Float3>(0);
    const auto w = group.attribute("angular_velocity").at<Float3>(0);
    const auto f = group.attribute("force").at<Float3>(0);
    expect_zero(v);
    expect_zero(w);
    expect_zero(f);
    EXPECT_EQ(captured_counts(set), std::vector<std::uint32_t>{1});
    EXPECT_EQ(free_sphere_count(set), 1u);
}

TEST(Sink, CaptureIsPermanentOverTenThousandSteps) {
    // A sphere falls through the sink under gravity and an external push; once captured it
    // must sit exactly at the centre with v = 0 every time we look, and the count stays 1,
    // although gravity and F_ext keep acting on everything else.
    auto sets = sink_case({{0, 1.5, 0}});
    auto& set = sets.active();
    set.parameters().set("gravity", Float3{0, -9.81f, 0});
    set.parameters().set("external_force", Float3{0.5f, 0, 0});
    set.parameters().set("dt", 1e-3f);
    dem::DemOptions options;
    options.program = "fused";  // fewer launches per step; same bits as "thesis"
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets), options);
    std::uint64_t captured_at = 0;
    for (int block = 0; block < 10; ++block) {
        simulator.run_iterations(1000);
        simulator.copy_to_host();
        const auto& group = simulator.data_sets().active().group(dem::kSpheres);
        if (group.attribute(kCaptured).at<std::uint32_t>(0) == 0)
            continue;
        if (captured_at == 0)
            captured_at = simulator.steps();
        const auto x = dem::centre(group, 0);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(x[c], double(float(kSinkCentre[c]))) << "step " << simulator.steps();
        const auto v = group.attribute("velocity").at<Float3>(0);
        expect_zero(v);
        EXPECT_EQ(simulator.labsphere()->captured_counts(), std::vector<std::uint32_t>{1});
    }
    // Falling 1 m takes ~0.45 s = 450 steps: captured in the first block, then 9 more looks.
    EXPECT_EQ(captured_at, 1000u);
    EXPECT_EQ(simulator.steps(), 10000u);
}

TEST(Sink, CapturedSpheresOnOneCentreExertNoForcesOnEachOther) {
    // Three spheres start inside the sink: all three are captured onto the same centre, so
    // their contacts have |x_i − x_j| = 0 — no direction, and no force (thesis §7.1). A NaN
    // would stop the run (the DEM guard) and show in F.
    auto sets = sink_case({{0.1, 0, 0}, {0, 0.2, 0}, {0, 0, -0.3}}, 0.25);
    sets.active().parameters().set("gravity", Float3{0, -9.81f, 0});
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    EXPECT_NO_THROW(simulator.run_iterations(100));
    EXPECT_EQ(simulator.labsphere()->captured_counts(), std::vector<std::uint32_t>{3});
    simulator.copy_to_host();
    const auto& group = simulator.data_sets().active().group(dem::kSpheres);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto f = group.attribute("force").at<Float3>(i);
        const auto t = group.attribute("torque").at<Float3>(i);
        expect_zero(f);
        expect_zero(t);
        EXPECT_TRUE(std::isfinite(group.attribute("max_overlap").at<float>(i)));
        EXPECT_EQ(dem::centre(group, i), dem::centre(group, 0));
    }
    // The reference agrees: no force between coincident centres.
    auto system = dem::load_reference<double>(simulator.data_sets().active());
    const auto contact = dem::sphere_contact(system, 0, 1);
    EXPECT_FALSE(contact.touching());
    EXPECT_TRUE(contact.force.allFinite());
}

TEST(Sink, InvalidSinksAreRefused) {
    auto sets = testing::empty_set();
    EXPECT_THROW(add_sink(sets.active(), {{0, 0, 0}, 0.0, 1, 1}), Error);    // radius
    EXPECT_THROW(add_sink(sets.active(), {{0, 0, 0}, 1.0, 1, 0.5}), Error);  // range < radius
    EXPECT_THROW(add_sink(sets.active(), {{0, 0, 0}, 1.0, -1, 2}), Error);   // strength
}

}  // namespace
}  // namespace viper::labsphere
