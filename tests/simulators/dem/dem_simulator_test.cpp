// Specification: the OpenCL DEM simulator integrates free flight exactly as velocity Verlet
// does, repeats itself bit for bit, and lets commands steer a running state.
#include "libcompute/simulators/dem/dem_simulator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "libcompute/runtime/error.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

DataSets one_data_set(const StepParameters& parameters, const Material& m = {}) {
    DataSets sets;
    auto& set = make_dem_data_set(sets.add("test"), parameters);
    add_material(set, m);
    return sets;
}

// A random gas of spheres in a box with walls (seeded), dense enough for many contacts.
DataSets random_box(std::size_t n, double side, std::uint64_t seed) {
    StepParameters parameters;
    parameters.dt = 1e-4;
    parameters.domain_min = {0, 0, 0};
    parameters.domain_max = {side, side, side};
    auto sets = one_data_set(parameters, {1000.f, 1e5f, 2.f, 2.f, 0.4f});
    auto& set = sets.active();
    add_box_walls(set, {0, 0, 0}, {side, side, side});
    std::mt19937_64 random(seed);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
    for (std::size_t i = 0; i < n; ++i) {
        Sphere s;
        s.radius = 0.4 + 0.1 * uniform();
        for (int c = 0; c < 3; ++c) {
            s.position[c] = 0.5 + (side - 1.0) * uniform();
            s.velocity[c] = uniform() - 0.5;
        }
        add_sphere(set, s);
    }
    set.capture_initial();
    return sets;
}

std::vector<std::byte> attribute_bytes(DemSimulator& simulator, const char* name) {
    const auto& a = simulator.data_sets().active().group(kSpheres).attribute(name);
    return {a.bytes(), a.bytes() + a.byte_size()};
}

TEST(DemSimulator, FreeFallIsExactParabola) {
    // One sphere, no walls: velocity Verlet is exact for a constant force, so after n steps
    // v = g n dt and x = x0 + g (n dt)^2 / 2 up to float rounding of the sums (relative 1e-6 over
    // 100 steps of ~1e-7 relative error each; the compensated position keeps x to ~1e-7).
    StepParameters parameters;
    parameters.dt = 1e-3;
    parameters.gravity = {0, -10, 0};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {1000.25, 50, -3}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(100);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    const double t = 0.1;
    EXPECT_NEAR(spheres.attribute("velocity").at<Float3>(0).y, -10 * t, 1e-6 * 10 * t);
    const auto c = centre(spheres, 0);
    EXPECT_NEAR(c[0], 1000.25, 1e-9);
    EXPECT_NEAR(c[1], 50 - 5 * t * t, 1e-6);
    EXPECT_NEAR(c[2], -3, 1e-9);
    EXPECT_EQ(simulator.steps(), 100u);
    // Time sums the float dt the kernels use.
    EXPECT_DOUBLE_EQ(simulator.time(), 100 * double(1e-3f));
}

TEST(DemSimulator, TwoRunsOnOneDeviceAreBitIdentical) {
    std::vector<std::byte> first[3];
    for (int run = 0; run < 2; ++run) {
        DemSimulator simulator(testing::test_context(), random_box(800, 8.0, 5));
        simulator.run_iterations(50);
        simulator.copy_to_host();
        const char* names[3] = {"position", "velocity", "angular_velocity"};
        for (int k = 0; k < 3; ++k) {
            auto bytes = attribute_bytes(simulator, names[k]);
            if (run == 0)
                first[k] = std::move(bytes);
            else
                EXPECT_TRUE(bytes == first[k]) << names[k] << " differs between runs";
        }
    }
}

TEST(DemSimulator, CommandsSteerTheDeviceState) {
    // Double every velocity with a command between iterations: the device continues from the
    // modified host values (copied down before, uploaded after the batch).
    StepParameters parameters;
    parameters.gravity = {0, 0, 0};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {0, 0, 0}, .velocity = {1, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(10);
    simulator.submit(commands::ModifyAttribute{kSpheres, "velocity.x", Op::Mul, 2.0f, {}});
    simulator.run_iterations(10);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    EXPECT_FLOAT_EQ(spheres.attribute("velocity").at<Float3>(0).x, 2.f);
    EXPECT_NEAR(centre(spheres, 0)[0], 10 * 1e-4 * 1 + 10 * 1e-4 * 2, 1e-9);
    EXPECT_TRUE(simulator.command_errors().empty());
}

TEST(DemSimulator, AddedSpheresJoinTheRun) {
    StepParameters parameters;
    parameters.gravity = {0, -1, 0};
    auto sets = one_data_set(parameters);
    add_sphere(sets.active(), Sphere{.position = {0, 0, 0}});
    DemSimulator simulator(testing::test_context(), std::move(sets));
    simulator.run_iterations(5);
    simulator.submit(commands::AddObjects{kSpheres, 3});
    for (std::size_t i = 1; i <= 3; ++i)  // apart from each other and from sphere 0
        simulator.submit(
            commands::SetAttributeElement{kSpheres, "position", i, Float3{3.f * float(i), 0, 0}});
    simulator.run_iterations(5);
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(kSpheres);
    ASSERT_EQ(spheres.size(), 4u);
    // The new spheres (default values but the position: at rest, mass 1) fell freely for 5
    // steps: v = -g t.
    EXPECT_NEAR(spheres.attribute("velocity").at<Float3>(3).y, -5e-4, 1e-9);
    EXPECT_TRUE(simulator.command_errors().empty());
}

TEST(DemSimulator, SphereWithAMissingMaterialIsRefusedNamingIt) {
    auto sets = one_data_set({});
    auto& spheres = sets.active().group(kSpheres);
    spheres.add_objects(1);
    spheres.attribute("material").set(0, 5u);
    try {
        DemSimulator simulator(testing::test_context(), std::move(sets));
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), ::testing::HasSubstr("sphere 0 has material 5"));
    }
}

}  // namespace
}  // namespace viper::dem
