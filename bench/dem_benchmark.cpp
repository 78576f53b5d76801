// dem_benchmark — DEM step throughput in particle-steps per second, and time per kernel.
//
//   build/release/bin/dem_benchmark --benchmark_out=dem.json --benchmark_out_format=json
//
// Scenes (bench_scenes.hpp; the same as bench/peers/lammps_dem.sh runs in LAMMPS):
//   dense:    simple-cubic lattice of touching spheres (R = 0.5, spacing 1.0), ~4.3 contacts per
//             sphere after settling, under gravity in a box of walls, no neighbour rebuilds needed
//   agitated: spacing 1.05, fast random velocities, ~0.2 contacts per sphere
//   *_shuffled: the same lattice stored in random memory order (a user's scene: placed at random,
//             read from a file, added by commands)
//   pour:     the embedded default scene (25 000 spheres placed at random, poured into a box),
//             its first 2020 steps
//   *_unsorted: the fast program without its spatial re-sort (DemOptions::fast_spatial_order),
//             the spheres in the data model's order: what the re-sort gains
// Programs: dense/agitated/pour run the thesis program (the reference path),
// dense_fast/agitated_fast the fast program (one vectorised kernel per step, dem_fast_step.hpp).
// Compare them as a ratio within one run: the machine is shared and absolute timings are noisy.
//   dense_fast_moving: dense_fast with the boundary in motion (thesis §6.4 "move boundary"): the
//             walls pulled up toward +R at up to 0.5 m/s, so every step moves them and the wall
//             lists are rebuilt each skin/2 of travel; its ratio to dense_fast is what a moving
//             boundary costs.
// Counters: particle_steps_per_second, and ms_per_step_<kernel> from profiling events.
#include <benchmark/benchmark.h>

#include "bench_loop.hpp"
#include "bench_scenes.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::dem {
namespace {

// Every case runs the same steps (20 warm-up, then 200 × 10 measured, as the 2000 steps of
// bench/peers/lammps_dem.sh), so a faster program does not reach later, costlier states of the
// scene than a slower one (the dense lattice settles into contact, agitated spheres collide and
// spin up).
constexpr int kIterations = 200;

void run_scene(benchmark::State& state, DataSets scene, const char* program,
               bool spatial_order = true) {
    ComputeContext context({.device = "", .profiling = true});
    const std::size_t n = scene.active().group(kSpheres).size();
    DemOptions options;
    options.program = program;
    options.fast_spatial_order = spatial_order;
    DemSimulator simulator(context, std::move(scene), options);
    bench::warm_up(simulator, context);
    const std::uint64_t steps = bench::timed_steps(state, simulator, context);
    bench::report_step_rates(state, context, steps, n);
    if (const auto* fast = simulator.fast_step_driver()) {
        // Share of groups whose neighbours are vector loads (spheres in spatial order).
        const auto groups = fast->group_counts();
        state.counters["ordered_groups"] = double(groups.ordered) / double(groups.groups);
        state.counters["ranked_groups"] = double(groups.ranked) / double(groups.groups);
        state.counters["offsets_per_group"] =
            groups.ordered ? double(groups.offsets) / double(groups.ordered) : 0.0;
    }
    state.counters["max_neighbours"] = simulator.broadphase().stats().max_neighbours;
    state.counters["neighbour_builds"] = double(simulator.neighbour_builds());
}

void run(benchmark::State& state, double spacing, double speed, const char* program = "thesis",
         bool moving_boundary = false, bool shuffled = false, bool spatial_order = true) {
    DataSets scene =
        bench::lattice_scene(static_cast<std::size_t>(state.range(0)), spacing, speed, shuffled);
    if (moving_boundary) {
        auto& parameters = scene.active().parameters();
        parameters.set("boundary_target", Float3{0.f, 0.5f, 0.f});
        parameters.set("boundary_response_time", 0.5f);
        parameters.set("boundary_max_speed", 0.5f);
    }
    run_scene(state, std::move(scene), program, spatial_order);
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
void dense_fast_moving(benchmark::State& state) {
    run(state, 1.0, 0.0, "fast", true);
}
void dense_shuffled(benchmark::State& state) {
    run(state, 1.0, 0.0, "thesis", false, true);
}
void dense_shuffled_fast(benchmark::State& state) {
    run(state, 1.0, 0.0, "fast", false, true);
}
void dense_shuffled_fast_unsorted(benchmark::State& state) {
    run(state, 1.0, 0.0, "fast", false, true, false);
}
void agitated_shuffled(benchmark::State& state) {
    run(state, 1.05, 2.0, "thesis", false, true);
}
void agitated_shuffled_fast(benchmark::State& state) {
    run(state, 1.05, 2.0, "fast", false, true);
}
// The embedded default scene (viper run without a scene): 25 000 spheres placed at random,
// poured into a box; the first 2020 steps of its fall.
void pour(benchmark::State& state) {
    run_scene(state, scene::load_default_scene().data_sets, "thesis");
}
void pour_fast(benchmark::State& state) {
    run_scene(state, scene::load_default_scene().data_sets, "fast");
}
void pour_fast_unsorted(benchmark::State& state) {
    run_scene(state, scene::load_default_scene().data_sets, "fast", false);
}

// The sizes of issue 3 and a fixed number of iterations (see kIterations).
void sizes(benchmark::internal::Benchmark* b) {
    for (const int n : {4096, 32768, 65536, 262144})
        b->Arg(n);
    b->Iterations(kIterations)->Unit(benchmark::kMillisecond)->UseRealTime();
}

// The default scene's sphere count (the argument only names it).
void default_scene_size(benchmark::internal::Benchmark* b) {
    b->Arg(scene::kDefaultSceneSpheres)->Iterations(kIterations);
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(dense)->Apply(sizes);
BENCHMARK(agitated)->Apply(sizes);
BENCHMARK(dense_fast)->Apply(sizes);
BENCHMARK(dense_fast_moving)->Apply(sizes);
BENCHMARK(agitated_fast)->Apply(sizes);
BENCHMARK(dense_shuffled)->Apply(sizes);
BENCHMARK(dense_shuffled_fast)->Apply(sizes);
BENCHMARK(dense_shuffled_fast_unsorted)->Apply(sizes);
BENCHMARK(agitated_shuffled)->Apply(sizes);
BENCHMARK(agitated_shuffled_fast)->Apply(sizes);
BENCHMARK(pour)->Apply(default_scene_size);
BENCHMARK(pour_fast)->Apply(default_scene_size);
BENCHMARK(pour_fast_unsorted)->Apply(default_scene_size);

}  // namespace
}  // namespace viper::dem

BENCHMARK_MAIN();
