// labsphere_fixtures.hpp — small LabSphere data sets and the forces the device and the CPU
// reference give for them.
#pragma once

#include <array>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/labsphere/labsphere_reference.hpp"
#include "support/test_context.hpp"

namespace viper::labsphere::testing {

// k_n = 1e4 N/m and nothing else: a resting sphere feels exactly F = k ξ n.
inline constexpr float kStiffness = 1e4f;

// A data set with one material and no gravity.
inline DataSets empty_set(const dem::Material& material = {.density = 1000.f,
                                                           .stiffness = kStiffness}) {
    DataSets sets;
    dem::StepParameters parameters;
    parameters.gravity = {0, 0, 0};
    parameters.dt = 1e-4;
    auto& set = dem::make_dem_data_set(sets.add("labsphere"), parameters);
    dem::add_material(set, material);
    return sets;
}

struct Forces {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

// F, T of sphere `i` after the force evaluation before the first step, on the device.
inline Forces device_forces(DataSets sets, std::size_t i = 0) {
    dem::DemSimulator simulator(viper::testing::test_context(), std::move(sets));
    simulator.copy_to_host();
    const auto& spheres = simulator.data_sets().active().group(dem::kSpheres);
    const auto f = spheres.attribute("force").at<Float3>(i);
    const auto t = spheres.attribute("torque").at<Float3>(i);
    return {{f.x, f.y, f.z}, {t.x, t.y, t.z}};
}

// The same from the CPU reference in Real.
template <class Real>
Forces reference_forces(const DataSets& sets, std::size_t i = 0) {
    auto system = dem::load_reference<Real>(sets.active());
    auto objects = load_labsphere<Real>(sets.active());
    prime(system, objects);
    return {system.force[i].template cast<double>(), system.torque[i].template cast<double>()};
}

}  // namespace viper::labsphere::testing
