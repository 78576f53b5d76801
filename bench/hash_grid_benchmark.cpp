// hash_grid_benchmark — the sorted hash grid broad phase: time of a rebuild and of a full build.
//
//   build/release/bin/hash_grid_benchmark --benchmark_out=hash_grid.json
//                                         --benchmark_out_format=json
//
// Scene: N spheres of R = 0.5 at uniform random centres in a cube filled to packing fraction
// 0.3 (side = cbrt(N * 4/3 pi R^3 / 0.3); 1M spheres: side 122.3, 123^3 cells, 21-bit cell
// indices), in random id order — the worst case for the sort (a simulator that reorders its data
// by sorted_ids() gives it nearly sorted keys).
//   build_cells   cell per particle + radix sort + cell starts + reorder (the "rebuild")
//   build         build_cells + the canonical neighbour lists (+ the read-back of the status)
//   *_cell_ordered  the same after renumbering the particles by sorted_ids() once, as a
//                 simulator that reorders its data would (keys arrive nearly sorted, lists are
//                 written in order)
//   uniform_grid  UniformGrid::build on the same scene, for comparison
// Times are wall-clock (UseRealTime: the work runs on the device's threads); each benchmark runs
// 5 repetitions and reports mean, median and stddev. Counters: ms_per_build_<kernel> from
// profiling events.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "broadphase/hash_grid.hpp"
#include "broadphase/uniform_grid.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {
namespace {

constexpr double kRadius = 0.5;
constexpr double kPacking = 0.3;

// The scene on the device; owns its buffers.
struct Scene {
    Scene(ComputeContext& context, std::size_t n) : buffers(context.buffers()) {
        const double side =
            std::cbrt(double(n) * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3) / kPacking);
        std::mt19937_64 random(1);
        auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
        std::vector<cl_float4> hi(n), lo(n);
        std::vector<float> radius(n, static_cast<float>(kRadius));
        for (std::size_t i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) {
                // The compensated pair (compensated.h): hi = round(x), lo = round(x - hi).
                const double x = side * uniform();
                hi[i].s[c] = static_cast<float>(x);
                lo[i].s[c] = static_cast<float>(x - double(hi[i].s[c]));
            }
            hi[i].s[3] = lo[i].s[3] = 0;
        }
        particles.position = buffers.create("bench position", n * sizeof(cl_float4));
        particles.position_low = buffers.create("bench position_low", n * sizeof(cl_float4));
        particles.radius = buffers.create("bench radius", n * sizeof(float));
        buffers.write(particles.position, std::span<const cl_float4>(hi));
        buffers.write(particles.position_low, std::span<const cl_float4>(lo));
        buffers.write(particles.radius, std::span<const float>(radius));
        particles.count = static_cast<std::uint32_t>(n);
        const auto s = static_cast<float>(side);
        settings = {static_cast<float>(kRadius), 0.f, {0, 0, 0}, {s, s, s}};
    }
    // Renumbers the particles in cell order, as a simulator does with HashGrid::sorted_ids()
    // to give the search and its own kernels memory locality (radii are all equal).
    void reorder_by_cell(ComputeContext& context) {
        HashGrid grid(context);
        grid.build_cells(particles, settings);
        const auto ids = buffers.read_all<std::uint32_t>(grid.sorted_ids());
        for (const auto id : {particles.position, particles.position_low}) {
            const auto old = buffers.read_all<cl_float4>(id);
            std::vector<cl_float4> sorted(particles.count);
            for (std::uint32_t p = 0; p < particles.count; ++p)
                sorted[p] = old[ids[p]];
            buffers.write(id, std::span<const cl_float4>(sorted));
        }
    }
    ~Scene() {
        for (const auto id : {particles.position, particles.position_low, particles.radius})
            buffers.destroy(id);
    }
    BufferManager& buffers;
    ParticleBuffers particles;
    BroadphaseSettings settings;
};

template <class Method, class Build>
void run(benchmark::State& state, Build build_once, bool cell_ordered = false) {
    ComputeContext context({.device = "", .profiling = true});
    Scene scene(context, static_cast<std::size_t>(state.range(0)));
    if (cell_ordered)
        scene.reorder_by_cell(context);
    Method method(context);
    for (int warm_up = 0; warm_up < 2; ++warm_up)  // JIT per local size, list capacity learnt
        build_once(method, scene);
    context.finish();
    context.kernels().reset_timings();
    std::uint64_t builds = 0;
    for (auto _ : state) {
        build_once(method, scene);
        context.finish();
        ++builds;
    }
    for (const auto& timing : context.kernels().timings())
        state.counters["ms_per_build_" + timing.kernel] = timing.total_ms / double(builds);
    state.counters["max_neighbours"] = method.stats().max_neighbours;
    state.counters["device_MiB"] = double(method.stats().device_bytes) / (1 << 20);
}

void build_cells(benchmark::State& state) {
    run<HashGrid>(state, [](HashGrid& grid, const Scene& scene) {
        grid.build_cells(scene.particles, scene.settings);
    });
}
void build(benchmark::State& state) {
    run<HashGrid>(state, [](HashGrid& grid, const Scene& scene) {
        grid.build(scene.particles, scene.settings);
    });
}
void build_cells_cell_ordered(benchmark::State& state) {
    run<HashGrid>(
        state,
        [](HashGrid& grid, const Scene& scene) {
            grid.build_cells(scene.particles, scene.settings);
        },
        true);
}
void build_cell_ordered(benchmark::State& state) {
    run<HashGrid>(
        state,
        [](HashGrid& grid, const Scene& scene) { grid.build(scene.particles, scene.settings); },
        true);
}
void uniform_grid(benchmark::State& state) {
    run<UniformGrid>(state, [](UniformGrid& grid, const Scene& scene) {
        grid.build(scene.particles, scene.settings);
    });
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(65536)->Arg(262144)->Arg(1048576);
    b->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5);
}

}  // namespace
}  // namespace viper

BENCHMARK(viper::build_cells)->Apply(viper::sizes);
BENCHMARK(viper::build)->Apply(viper::sizes);
BENCHMARK(viper::build_cells_cell_ordered)->Apply(viper::sizes);
BENCHMARK(viper::build_cell_ordered)->Apply(viper::sizes);
BENCHMARK(viper::uniform_grid)->Apply(viper::sizes);
BENCHMARK_MAIN();
