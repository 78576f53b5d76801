// sph_benchmark — SPH step throughput in particle-steps per second, time per kernel and
// neighbour statistics, on 3D dam breaks (docs/sph.md; results in docs/benchmarks.md, "SPH").
//
//   build/release/bin/sph_benchmark --benchmark_out=sph.json --benchmark_out_format=json
//
// Scene: sph::build_dam_break with a column a × 2a × a (a/s = 20, 32, 50: 16 000, 65 536 and
// 250 000 particles, s = 5 mm, h = 1.9 s, Tait, c0 = 10 √(2 g 2a)) in a tank 5a × 3a × a.
// Programs: dam_break_fast runs SphFastStep (kernels/sph/sph_fast_step.cl, the target:
// ≥ 1.5e7 particle-steps/s at 64k), dam_break_readable the readable program of SphSimulator
// (one work-item per particle over the broad phase's neighbour lists). Compare them as a ratio
// within one run: the machine is shared and absolute timings are noisy.
// Counters: particle_steps_per_second, ms_per_step_<kernel> from profiling events; for the fast
// step the mean candidates and within-h neighbours per particle and the sorts per step.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include <sys/resource.h>
#include <span>
#include <vector>

#include "bench_loop.hpp"
#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/simulators/sph/sph_fast_step.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"

namespace viper::sph {
namespace {

// Every case runs the same steps (20 warm-up, then kIterations × 10 measured), so a faster
// program does not reach later states of the flow than a slower one.
constexpr int kIterations = 30;
constexpr int kStepsPerIteration = 10;

// A 3D dam break with a column of side `cells` spacings (2 cells high, `cells` deep).
DamBreakSpec dam_break_spec(int cells) {
    DamBreakSpec spec;
    spec.spacing = 0.005;
    spec.column_width = cells * spec.spacing;
    spec.height_ratio = 2;
    spec.depth = spec.column_width;
    spec.tank_length = 5 * spec.column_width;
    spec.tank_height = 3 * spec.column_width;
    return spec;
}

// The fluid group's attributes as device buffers (what the data model's simulation buffers
// hold), with F = 0: the first half kick is then a plain drift, fine for timing.
struct DeviceFluid {
    DeviceFluid(ComputeContext& context, const DataSet& set) : buffers(context.buffers()) {
        const auto& group = set.group(kFluid);
        const auto n = group.size();
        auto float4s = [&](const char* name) {
            std::vector<cl_float4> out(n);
            for (std::size_t i = 0; i < n; ++i) {
                const auto& v = group.attribute(name).at<Float3>(i);
                out[i] = cl_float4{{v.x, v.y, v.z, 0.f}};
            }
            return upload(name, out);
        };
        binding.count = static_cast<std::uint32_t>(n);
        binding.position = float4s("position");
        binding.position_low = float4s("position_low");
        binding.velocity = float4s("velocity");
        binding.force = upload("force", std::vector<cl_float4>(n, cl_float4{}));
        binding.density = upload("density", std::vector<float>(n, 0.f));
        binding.pressure = upload("pressure", std::vector<float>(n, 0.f));
    }
    ~DeviceFluid() {
        for (BufferId id : {binding.position, binding.position_low, binding.velocity, binding.force,
                            binding.density, binding.pressure})
            buffers.destroy(id);
    }
    template <class T>
    BufferId upload(const char* name, const std::vector<T>& values) {
        const auto id = buffers.create(std::string("bench ") + name, values.size() * sizeof(T));
        buffers.write(id, std::span<const T>(values));
        return id;
    }
    BufferManager& buffers;
    SphFastBinding binding;
};

// Process CPU time (all threads: PoCL's workers included), seconds.
double cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) {
        return double(t.tv_sec) + 1e-6 * double(t.tv_usec);
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Counters. The machine is shared, so besides the wall-clock rate the benchmark reports the rate
// the process's CPU time allows on all cores (cpu_particle_steps_per_second: particle-steps per
// (CPU seconds / cores)), what an otherwise idle machine would give if the kernels scale over
// its cores (PoCL runs one work-group per core at a time and sleeps between launches).
void report(benchmark::State& state, ComputeContext& context, std::uint64_t steps, std::size_t n,
            double cpu) {
    bench::report_step_rates(state, context, steps, n);
    const double cores = std::max(1u, std::thread::hardware_concurrency());
    state.counters["cpu_particle_steps_per_second"] = double(steps) * double(n) / (cpu / cores);
    state.counters["particles"] = double(n);
    // The fastest launch of each kernel: the machine is shared, and the minimum is the figure
    // least disturbed by other work (a kernel runs once per step, apart from the sort's).
    for (const auto& timing : context.kernels().timings())
        state.counters["ms_min_" + timing.kernel] = timing.min_ms;
}

void dam_break_fast(benchmark::State& state) {
    ComputeContext context({.device = "", .profiling = true});
    DataSet set("dam break");
    const auto n = build_dam_break(set, dam_break_spec(int(state.range(0))));
    const auto params = device_parameters(fluid_parameters(set), std::uint32_t(n));
    DeviceFluid fluid(context, set);
    SphFastStep fast(context, unsigned(state.range(1)), float(state.range(2)) / 100.f);
    fast.enter(fluid.binding, params);
    // Warm-up: JIT per local size, the first sorts; the flowing variants run on until the
    // column has collapsed into a fast flow (more sorts).
    for (int s = 0; s < std::max<int>(20, int(state.range(3))); ++s)
        fast.step(params);
    context.finish();
    context.kernels().reset_timings();
    const auto sorts_before = fast.statistics().sorts;
    std::uint64_t steps = 0;
    const double cpu_start = cpu_seconds();
    for (auto _ : state) {
        for (int s = 0; s < kStepsPerIteration; ++s)
            fast.step(params);
        context.finish();
        steps += kStepsPerIteration;
    }
    report(state, context, steps, n, cpu_seconds() - cpu_start);
    const auto stats = fast.statistics();
    state.counters["sorts_per_step"] = double(stats.sorts - sorts_before) / double(steps);
    state.counters["mean_candidates"] = stats.mean_candidates;
    state.counters["mean_neighbours"] = stats.mean_neighbours;
    state.counters["max_neighbours"] = stats.max_neighbours;
}

void dam_break_readable(benchmark::State& state) {
    ComputeContext context({.device = "", .profiling = true});
    DataSets sets;
    const auto n = build_dam_break(sets.add("dam break"), dam_break_spec(int(state.range(0))));
    SphSimulator simulator(context, std::move(sets));
    bench::warm_up(simulator, context);
    const double cpu_start = cpu_seconds();
    const std::uint64_t steps = bench::timed_steps(state, simulator, context, kStepsPerIteration);
    report(state, context, steps, n, cpu_seconds() - cpu_start);
    state.counters["max_neighbours"] = simulator.broadphase().stats().max_neighbours;
    state.counters["neighbour_builds"] = double(simulator.neighbour_builds());
}

// The cost of the guards (docs/sph.md, "Guards"): the readable program with its "check" step
// (arg check = 1: a non-finite flag every step, a 4-byte read back; the measuring pass every
// 10 steps) against the same program without it (check = 0). Their ratio of ms per step,
// within one run, bounds what the per-step flag costs (it includes the measuring checks).
void dam_break_readable_guard(benchmark::State& state) {
    ComputeContext context({.device = "", .profiling = true});
    DataSets sets;
    const auto n = build_dam_break(sets.add("dam break"), dam_break_spec(int(state.range(0))));
    SphSimulator simulator(context, std::move(sets));
    if (state.range(1) == 0) {
        auto steps = SphSimulator::readable_program();
        steps.erase(std::find(steps.begin(), steps.end(), "check"));
        simulator.control_sequence().program(steps);
    }
    bench::warm_up(simulator, context);
    const double cpu_start = cpu_seconds();
    const std::uint64_t steps = bench::timed_steps(state, simulator, context, kStepsPerIteration);
    report(state, context, steps, n, cpu_seconds() - cpu_start);
}

// Column sides of 20, 32 and 50 spacings: 16 000, 65 536 and 250 000 particles.
void sizes(benchmark::internal::Benchmark* b) {
    for (const int cells : {20, 32, 50})
        b->Arg(cells);
    b->Iterations(kIterations)->Unit(benchmark::kMillisecond)->UseRealTime();
}

// Fast step: column side, vector width, skin in % of h.
void fast_sizes(benchmark::internal::Benchmark* b) {
    for (const int cells : {20, 32, 50})
        b->Args({cells, 16, 10, 20});
    b->Iterations(kIterations)->Unit(benchmark::kMillisecond)->UseRealTime();
    b->ArgNames({"side", "width", "skin", "warmup"});
}
// Variants at 64k: width 8, skins 0.05 to 0.4 h, at the start and after 2000 steps (t = 0.17 s:
// the front runs at ~√(2 g H), and particles cross skin/2 every few steps).
void fast_variants(benchmark::internal::Benchmark* b) {
    b->Args({32, 8, 10, 20});
    for (const int warmup : {20, 2000})
        for (const int skin : {5, 10, 20, 40})
            b->Args({32, 16, skin, warmup});
    b->Iterations(kIterations)->Unit(benchmark::kMillisecond)->UseRealTime();
    b->ArgNames({"side", "width", "skin", "warmup"});
}

BENCHMARK(dam_break_fast)->Apply(fast_sizes);
BENCHMARK(dam_break_fast)->Name("dam_break_fast_variants")->Apply(fast_variants);
BENCHMARK(dam_break_readable)->Apply(sizes);
BENCHMARK(dam_break_readable_guard)
    ->ArgsProduct({{20, 32}, {0, 1}})
    ->ArgNames({"side", "check"})
    ->Iterations(kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace viper::sph

BENCHMARK_MAIN();
