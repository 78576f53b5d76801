// steering_session_benchmark — how long a steering command takes from submit to applied, with
// the simulator running in its own thread (thesis §3.1: commands wait for the end of the
// current iteration, so the latency is about one step plus the host↔device copies around a
// command batch).
//
//   build/release/bin/steering_session_benchmark --benchmark_repetitions=5
//
// Cases, on the fast DEM program over the agitated lattice (bench_scenes.hpp) of 4096 and
// 65536 spheres:
//   print_parameter: `print dt`, applied when its reply arrives (Session::take_replies);
//   select_filtered: `select all spheres with velocity larger than 1`, a pass over every sphere;
//   step_alone:      one step of the same simulator without a thread (run_iterations(1)), the
//                    floor the latencies are compared with, in the same run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>

#include "bench_scenes.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/steering/session.hpp"

namespace viper::steering {
namespace {

// The fast DEM program on the agitated lattice of state.range(0) spheres, 20 steps in (kernel
// builds and the first neighbour lists done).
std::unique_ptr<dem::DemSimulator> agitated_fast(ComputeContext& context, benchmark::State& state) {
    dem::DemOptions options;
    options.program = "fast";
    auto simulator = std::make_unique<dem::DemSimulator>(
        context, bench::lattice_scene(static_cast<std::size_t>(state.range(0)), 1.05, 2.0),
        options);
    simulator->run_iterations(20);
    return simulator;
}

void latency(benchmark::State& state, const Command& command) {
    ComputeContext context({.device = "", .profiling = false});
    auto owned = agitated_fast(context, state);
    dem::DemSimulator& simulator = *owned;
    simulator.start_thread();
    Session session(simulator);
    simulator.submit(commands::Start{});
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        session.submit(command);
        while (session.take_replies().empty())
            std::this_thread::yield();
        state.SetIterationTime(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    simulator.stop();
    state.counters["steps_during_run"] = double(simulator.iteration());
}

void print_parameter(benchmark::State& state) {
    latency(state, Print{Target::Parameter, "dt"});
}
void select_filtered(benchmark::State& state) {
    latency(state,
            Select{.type = "sphere",
                   .count = std::nullopt,
                   .random = false,
                   .seed = 0,
                   .filter = Filter{Target::Attribute, "velocity", -1, Comparison::Larger, 1}});
}
void step_alone(benchmark::State& state) {
    ComputeContext context({.device = "", .profiling = false});
    auto simulator = agitated_fast(context, state);
    for (auto _ : state) {
        simulator->run_iterations(1);
        context.finish();
    }
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
}

BENCHMARK(print_parameter)->Apply(sizes)->UseManualTime()->Iterations(50);
BENCHMARK(select_filtered)->Apply(sizes)->UseManualTime()->Iterations(50);
BENCHMARK(step_alone)->Apply(sizes)->UseRealTime()->Iterations(50);

}  // namespace
}  // namespace viper::steering

BENCHMARK_MAIN();
