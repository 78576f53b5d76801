// operations_support.hpp — data sets for the tests of the steering operations.
#pragma once

// The commands are written with designated initializers naming only what a phrase sets; GCC 12
// warns (-Wmissing-field-initializers) for every omitted member of class type even though each
// has a default member initializer.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <cstdint>
#include <random>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/steering/operations.hpp"

namespace viper::steering::testing {

inline double uniform(std::mt19937_64& random) {
    return double(random() >> 11) * 0x1.0p-53;
}

// `n` DEM spheres with random radii, velocities, spins and one of `materials` random materials,
// in a box of walls (material 0) with the domain [0, side]³; nothing selected.
inline DataSet& random_dem(DataSets& sets, std::size_t n, std::uint64_t seed,
                           std::size_t materials = 4, double side = 100) {
    dem::StepParameters p;
    p.domain_min = {0, 0, 0};
    p.domain_max = {side, side, side};
    auto& set = dem::make_dem_data_set(sets.add("random"), p);
    std::mt19937_64 random(seed);
    for (std::size_t m = 0; m < materials; ++m)
        dem::add_material(set, {float(500 + 1000 * uniform(random)),
                                float(1e5 * (1 + uniform(random))), float(10 * uniform(random)),
                                float(10 * uniform(random)), float(uniform(random))});
    dem::add_box_walls(set, {0, 0, 0}, {side, side, side});
    for (std::size_t i = 0; i < n; ++i) {
        dem::Sphere s;
        s.radius = 0.2 + 0.3 * uniform(random);
        for (int c = 0; c < 3; ++c) {
            s.position[c] = 1 + (side - 2) * uniform(random);
            s.velocity[c] = 10 * (uniform(random) - 0.5);
            s.angular_velocity[c] = uniform(random) - 0.5;
        }
        s.material = static_cast<std::uint32_t>(random() % materials);
        dem::add_sphere(set, s);
    }
    return set;
}

inline std::vector<std::size_t> selected(const ObjectGroup& group) {
    std::vector<std::size_t> out;
    const auto& a = group.attribute(kSelectionAttribute);
    for (std::size_t i = 0; i < group.size(); ++i)
        if (a.at<std::uint32_t>(i) != 0)
            out.push_back(i);
    return out;
}

inline void select_indices(ObjectGroup& group, const std::vector<std::size_t>& indices) {
    auto& a = group.attribute(kSelectionAttribute);
    for (std::size_t i = 0; i < group.size(); ++i)
        a.set(i, 0u);
    for (std::size_t i : indices)
        a.set(i, 1u);
}

}  // namespace viper::steering::testing
