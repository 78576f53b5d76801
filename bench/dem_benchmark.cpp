// dem_benchmark — DEM step throughput in particle-steps per second, and time per kernel.
//
//   build/release/bin/dem_benchmark --benchmark_out=dem.json --benchmark_out_format=json
//
// Scenes (the same as bench/peers/lammps_dem.sh runs in LAMMPS):
//   dense:    simple-cubic lattice of touching spheres (R = 0.5, spacing 1.0), ~4.3 contacts per
//             sphere after settling, under gravity in a box of walls, no neighbour rebuilds needed
//   agitated: spacing 1.05, fast random velocities, ~0.2 contacts per sphere
// Programs: dense/agitated run the thesis program (the reference path), dense_fast/agitated_fast
// the fast program (one vectorised kernel per step, dem_fast_step.hpp). Compare them as a ratio
// within one run: the machine is shared and absolute timings are noisy.
// Counters: particle_steps_per_second, and ms_per_step_<kernel> from profiling events.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"

namespace viper::dem {
namespace {

// R = 0.5 m, ρ = 1000 kg/m³: m = 523.6 kg, m_eff = 261.8 kg. k = 1e7 N/m keeps the weight of
// a 64-layer column below 2% overlap; c = 2e4 N·s/m gives ζ ≈ 0.2 (e ≈ 0.5);
// t_c ≈ π √(m_eff / k) = 1.6e-2 s, so dt = 1e-4 resolves a contact with ~160 steps.
// The same numbers are in bench/peers/lammps_dem.sh.
constexpr double kDt = 1e-4;
// Every case runs the same steps (20 warm-up, then 200 × 10 measured, as the 2000 steps of
// bench/peers/lammps_dem.sh), so a faster program does not reach later, costlier states of the
// scene than a slower one (the dense lattice settles into contact, agitated spheres collide and
// spin up).
constexpr int kIterations = 200;
const Material kMaterial{1000.f, 1e7f, 2e4f, 2e4f, 0.5f};

DataSets lattice(std::size_t n, double spacing, double speed) {
    const auto side = static_cast<std::size_t>(std::ceil(std::cbrt(double(n))));
    StepParameters parameters;
    parameters.dt = kDt;
    const double extent = double(side) * spacing;
    parameters.domain_min = {0, 0, 0};
    parameters.domain_max = {extent, extent, extent};
    DataSets sets;
    auto& set = make_dem_data_set(sets.add("benchmark"), parameters);
    add_material(set, kMaterial);
    add_box_walls(set, {0, 0, 0}, {extent, extent, extent});
    std::mt19937_64 random(1);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53 - 0.5; };
    std::size_t placed = 0;
    for (std::size_t z = 0; z < side && placed < n; ++z)
        for (std::size_t y = 0; y < side && placed < n; ++y)
            for (std::size_t x = 0; x < side && placed < n; ++x, ++placed) {
                Sphere s;
                s.position = {(double(x) + 0.5) * spacing, (double(y) + 0.5) * spacing,
                              (double(z) + 0.5) * spacing};
                s.velocity = {speed * uniform(), speed * uniform(), speed * uniform()};
                add_sphere(set, s);
            }
    return sets;
}

void run(benchmark::State& state, double spacing, double speed, const char* program = "thesis") {
    ComputeContext context({.device = "", .profiling = true});
    const auto n = static_cast<std::size_t>(state.range(0));
    DemOptions options;
    options.program = program;
    DemSimulator simulator(context, lattice(n, spacing, speed), options);
    simulator.run_iterations(20);  // warm-up: JIT per local size, first neighbour lists
    context.finish();
    context.kernels().reset_timings();
    std::uint64_t steps = 0;
    for (auto _ : state) {
        simulator.run_iterations(10);
        context.finish();
        steps += 10;
    }
    const double particle_steps = double(steps) * double(n);
    state.counters["particle_steps_per_second"] =
        benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
    for (const auto& timing : context.kernels().timings())
        state.counters["ms_per_step_" + timing.kernel] = timing.total_ms / double(steps);
    if (const auto* fast = simulator.fast_step_driver()) {
        // Share of groups whose neighbours are vector loads (spheres in spatial order).
        const auto groups = fast->group_counts();
        state.counters["ordered_groups"] = double(groups.ordered) / double(groups.groups);
    }
    state.counters["max_neighbours"] = simulator.broadphase().stats().max_neighbours;
    state.counters["neighbour_builds"] = double(simulator.neighbour_builds());
}

void dense(benchmark::State& state) {
    run(state, 1.0, 0.0);
}
void agitated(benchmark::State& state) {
    run(state, 1.05, 2.0);
}
void dense_fast(benchmark::State& state) {
    run(state, 1.0, 0.0, "fast");
}
void agitated_fast(benchmark::State& state) {
    run(state, 1.05, 2.0, "fast");
}

BENCHMARK(dense)
    ->Arg(4096)
    ->Arg(32768)
    ->Arg(65536)
    ->Arg(262144)
    ->Iterations(kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(agitated)
    ->Arg(4096)
    ->Arg(32768)
    ->Arg(65536)
    ->Arg(262144)
    ->Iterations(kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(dense_fast)
    ->Arg(4096)
    ->Arg(32768)
    ->Arg(65536)
    ->Arg(262144)
    ->Iterations(kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(agitated_fast)
    ->Arg(4096)
    ->Arg(32768)
    ->Arg(65536)
    ->Arg(262144)
    ->Iterations(kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace viper::dem

BENCHMARK_MAIN();
