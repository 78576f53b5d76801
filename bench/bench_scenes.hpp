// bench_scenes.hpp — the scenes the benchmark suites share (and bench/peers/lammps_dem.sh
// rebuilds in LAMMPS).
//
// R = 0.5 m, ρ = 1000 kg/m³: m = 523.6 kg, m_eff = 261.8 kg. k = 1e7 N/m keeps the weight of
// a 64-layer column below 2% overlap; c = 2e4 N·s/m gives ζ ≈ 0.2 (e ≈ 0.5);
// t_c ≈ π √(m_eff / k) = 1.6e-2 s, so dt = 1e-4 resolves a contact with ~160 steps.
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include "libcompute/simulators/dem/dem_data.hpp"

namespace viper::bench {

constexpr double kDt = 1e-4;
inline const dem::Material kMaterial{1000.f, 1e7f, 2e4f, 2e4f, 0.5f};

// n spheres on a simple-cubic lattice of `spacing` (1.0: touching) in a box of walls, under
// gravity, with random velocities |v_i| <= speed·√3/2 (seeded).
//   dense:    spacing 1.0, speed 0: ~4.3 contacts per sphere after settling, no rebuilds
//   agitated: spacing 1.05, speed 2: ~0.2 contacts per sphere, regular rebuilds
// shuffled: the same spheres stored in a random (seeded) order, as a user's scene is: spheres
// placed at random, read from a file or added by commands.
inline DataSets lattice_scene(std::size_t n, double spacing, double speed, bool shuffled = false) {
    const auto side = static_cast<std::size_t>(std::ceil(std::cbrt(double(n))));
    dem::StepParameters parameters;
    parameters.dt = kDt;
    const double extent = double(side) * spacing;
    parameters.domain_min = {0, 0, 0};
    parameters.domain_max = {extent, extent, extent};
    DataSets sets;
    auto& set = dem::make_dem_data_set(sets.add("benchmark"), parameters);
    dem::add_material(set, kMaterial);
    dem::add_box_walls(set, {0, 0, 0}, {extent, extent, extent});
    std::mt19937_64 random(1);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53 - 0.5; };
    std::vector<dem::Sphere> spheres;
    spheres.reserve(n);
    for (std::size_t z = 0; z < side && spheres.size() < n; ++z)
        for (std::size_t y = 0; y < side && spheres.size() < n; ++y)
            for (std::size_t x = 0; x < side && spheres.size() < n; ++x) {
                dem::Sphere s;
                s.position = {(double(x) + 0.5) * spacing, (double(y) + 0.5) * spacing,
                              (double(z) + 0.5) * spacing};
                s.velocity = {speed * uniform(), speed * uniform(), speed * uniform()};
                spheres.push_back(s);
            }
    if (shuffled)  // Fisher–Yates with our own index mapping: the same order everywhere
        for (std::size_t i = spheres.size() - 1; i > 0; --i)
            std::swap(spheres[i], spheres[random() % (i + 1)]);
    for (const auto& s : spheres)
        dem::add_sphere(set, s);
    return sets;
}

}  // namespace viper::bench
