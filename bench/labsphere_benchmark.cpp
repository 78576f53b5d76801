// labsphere_benchmark — what the LabSphere steps cost (thesis §3.2: "none of the additional
// work is done if the new object type is not used ... virtually reducing the overhead to zero").
//
//   build/release/bin/labsphere_benchmark --benchmark_min_time=0.5
//
// All cases run the dense lattice of bench_scenes.hpp (the dem_benchmark scene) with the thesis
// program:
//   plain_before:  the control sequence as it was before the LabSphere steps existed
//   plain:         today's thesis program (three more steps, no-ops without LabSphere objects)
//   labsphere:     the same spheres plus a double-sphere boundary around the box, 64 wedges and
//                  4 sinks placed so that nothing touches (the cost of the tests alone)
// Compare plain against plain_before as a ratio within one run (the machine is shared).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "bench_loop.hpp"
#include "bench_scenes.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"

namespace viper::labsphere {
namespace {

constexpr int kIterations = 100;

enum class Case { plain_before, plain, labsphere };

void add_far_objects(DataSet& set, double extent) {
    const double centre = 0.5 * extent;
    // The box fits inside the outer sphere; the inner sphere is far below the lattice's corner.
    set_double_sphere_boundary(set, {{centre, centre, centre}, 0.01, extent, 0});
    for (int k = 0; k < 64; ++k) {  // triangles above the box, out of reach
        const double x = extent * (k % 8) / 8.0, z = extent * (k / 8) / 8.0;
        const double y = extent + 2 + 0.1 * k;
        add_wedge(set, {{x, y, z}, {x + 1, y, z}, {x, y, z + 1}, 0});
    }
    for (int k = 0; k < 4; ++k)
        add_sink(set, {{-3.0 - k, -3.0, -3.0}, 0.5, 1.0, 1.0});
}

void run(benchmark::State& state, Case which) {
    ComputeContext context({.device = "", .profiling = true});
    const auto n = static_cast<std::size_t>(state.range(0));
    auto sets = bench::lattice_scene(n, 1.0, 0.0);
    if (which == Case::labsphere) {
        const auto side = std::ceil(std::cbrt(double(n)));
        add_far_objects(sets.active(), side);
    }
    dem::DemSimulator simulator(context, std::move(sets));
    if (which == Case::plain_before) {
        auto steps = dem::DemSimulator::thesis_program();
        std::erase_if(steps, [](const std::string& step) {
            return step == "double sphere boundary" || step == "wedge collisions" ||
                   step == "sinks";
        });
        simulator.control_sequence().program(steps);
    }
    bench::warm_up(simulator, context);
    const std::uint64_t steps = bench::timed_steps(state, simulator, context);
    bench::report_step_rates(state, context, steps, n, "labsphere");
}

void plain_before(benchmark::State& state) {
    run(state, Case::plain_before);
}
void plain(benchmark::State& state) {
    run(state, Case::plain);
}
void labsphere(benchmark::State& state) {
    run(state, Case::labsphere);
}

void sizes(benchmark::internal::Benchmark* b) {
    for (const int n : {4096, 32768})
        b->Arg(n);
    b->Iterations(kIterations)->Unit(benchmark::kMillisecond)->UseRealTime();
}

// Interleaved so that load changes on the shared machine hit all cases alike.
BENCHMARK(plain_before)->Apply(sizes);
BENCHMARK(plain)->Apply(sizes);
BENCHMARK(labsphere)->Apply(sizes);
BENCHMARK(plain_before)->Apply(sizes);
BENCHMARK(plain)->Apply(sizes);

}  // namespace
}  // namespace viper::labsphere

BENCHMARK_MAIN();
