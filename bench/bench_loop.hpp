// bench_loop.hpp — what the simulator benchmarks share: a warm-up, then a fixed number of
// simulator iterations per benchmark iteration, each waited for on the device, and the rates.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "libcompute/runtime/opencl/context.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/runtime/simulator/simulator.hpp"

namespace viper::bench {

// 20 iterations before timing (PoCL compiles per local size; the first neighbour lists are
// built), then the kernel timings start from zero.
inline void warm_up(Simulator& simulator, ComputeContext& context) {
    simulator.run_iterations(20);
    context.finish();
    context.kernels().reset_timings();
}

// Every benchmark iteration runs `per_iteration` steps and waits for the device. Returns the
// steps timed.
inline std::uint64_t timed_steps(benchmark::State& state, Simulator& simulator,
                                 ComputeContext& context, std::uint64_t per_iteration = 10) {
    std::uint64_t steps = 0;
    for (auto _ : state) {
        simulator.run_iterations(per_iteration);
        context.finish();
        steps += per_iteration;
    }
    return steps;
}

// Counters particle_steps_per_second and ms_per_step_<kernel> for the kernels whose names start
// with `kernel_prefix` (all by default).
inline void report_step_rates(benchmark::State& state, ComputeContext& context, std::uint64_t steps,
                              std::size_t particles, const std::string& kernel_prefix = {}) {
    state.counters["particle_steps_per_second"] =
        benchmark::Counter(double(steps) * double(particles), benchmark::Counter::kIsRate);
    for (const auto& timing : context.kernels().timings())
        if (timing.kernel.rfind(kernel_prefix, 0) == 0)
            state.counters["ms_per_step_" + timing.kernel] = timing.total_ms / double(steps);
}

}  // namespace viper::bench
