// broadphase_benchmark — the neighbour-search methods compared (thesis §3.2; docs/broadphase.md).
//
//   build/release/bin/broadphase_benchmark --benchmark_out=broadphase.json
//       --benchmark_out_format=json [--benchmark_filter=build/]
//
// build/<method>/<N>/phi:<percent>: one build() of the method (every kernel, the overflow
//   readbacks) per iteration, for random clouds of R = 0.5 at packing fractions 5, 30 and 55 %
//   (overlaps allowed), with the offset of the method's default rebuild policy. Counters:
//   device_MiB (what the method holds), neighbours_per_particle (mean list length).
// dem_step/<method>/<scene>/<N>: DEM steps on the dense and agitated lattices of
//   bench_scenes.hpp with the method and its default rebuild policy: particle_steps_per_second,
//   builds_per_step and ms_per_step_<kernel> (dem_sphere_collisions is the traversal, the
//   contact-force pass over the lists).
// neighbour_lists tests all pairs (O(N²)): it runs up to N = 65536 only.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "bench_loop.hpp"
#include "bench_scenes.hpp"
#include "broadphase/broadphase.hpp"
#include "broadphase/rebuild_policy.hpp"
#include "libcompute/runtime/data/device_sync.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"

namespace viper::bench {
namespace {

constexpr double kRadius = 0.5;
constexpr std::size_t kAllPairsLimit = 65536;

ComputeContext& context() {
    static ComputeContext shared({.device = "", .profiling = true});
    return shared;
}

// A random cloud of n spheres at packing fraction phi as a DEM data set on the device.
struct Cloud {
    DataSets sets;
    ParticleBuffers particles;
    float side = 0;

    Cloud(std::size_t n, double phi) {
        side = static_cast<float>(
            std::cbrt(double(n) * (4.0 / 3.0) * M_PI * std::pow(kRadius, 3) / phi));
        dem::StepParameters parameters;
        parameters.domain_max = {side, side, side};
        auto& set = dem::make_dem_data_set(sets.add("cloud"), parameters);
        dem::add_material(set, kMaterial);
        std::mt19937_64 random(n);
        auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53 * side; };
        for (std::size_t i = 0; i < n; ++i) {
            dem::Sphere s;
            s.position = {uniform(), uniform(), uniform()};
            s.radius = kRadius;
            dem::add_sphere(set, s);
        }
        auto& buffers = context().buffers();
        allocate_device_buffers(sets, buffers, BufferRole::Simulation);
        push_dirty(set, buffers, BufferRole::Simulation);
        const auto& spheres = set.group(dem::kSpheres);
        auto id = [&](const char* name) { return spheres.attribute(name).simulation_buffer(); };
        particles = {id("position"), id("position_low"), id("radius"),
                     static_cast<std::uint32_t>(n)};
    }
    ~Cloud() { release_device_buffers(sets, context().buffers(), BufferRole::Simulation); }
};

void build(benchmark::State& state, const std::string& method, std::size_t n, double phi) {
    const Cloud cloud(n, phi);
    const auto policy = default_rebuild_policy(method);
    const BroadphaseSettings settings{static_cast<float>(kRadius),
                                      policy.offset_fraction * static_cast<float>(kRadius),
                                      {0, 0, 0},
                                      {cloud.side, cloud.side, cloud.side}};
    try {
        auto broadphase = make_broadphase(method, context());
        broadphase->build(cloud.particles, settings);  // warm-up: JIT, capacities
        for (auto _ : state)
            broadphase->build(cloud.particles, settings);
        const auto counts = context().buffers().read_all<std::uint32_t>(broadphase->lists().counts);
        state.counters["neighbours_per_particle"] =
            double(std::accumulate(counts.begin(), counts.begin() + n, std::uint64_t{0})) /
            double(n);
        state.counters["device_MiB"] = double(broadphase->stats().device_bytes) / (1 << 20);
    } catch (const Error& error) {
        state.SkipWithError(error.what());  // e.g. projected_grid refusing its memory
    }
}

void dem_step(benchmark::State& state, const std::string& method, std::size_t n, double spacing,
              double speed) {
    dem::DemOptions options;
    options.broadphase = method;
    dem::DemSimulator simulator(context(), lattice_scene(n, spacing, speed), options);
    warm_up(simulator, context());
    const auto builds_before = simulator.neighbour_builds();
    const std::uint64_t steps = timed_steps(state, simulator, context());
    report_step_rates(state, context(), steps, n);
    state.counters["builds_per_step"] =
        double(simulator.neighbour_builds() - builds_before) / double(steps);
}

void register_all() {
    for (const auto& method : broadphase_names()) {
        for (const std::size_t n :
             {std::size_t{4096}, std::size_t{65536}, std::size_t{262144}, std::size_t{1048576}}) {
            if (method == "neighbour_lists" && n > kAllPairsLimit)
                continue;
            for (const int percent : {5, 30, 55}) {
                const auto name =
                    "build/" + method + "/" + std::to_string(n) + "/phi:" + std::to_string(percent);
                benchmark::RegisterBenchmark(
                    name.c_str(),
                    [=](benchmark::State& state) { build(state, method, n, percent / 100.0); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
        }
    }
    for (const auto& method : broadphase_names()) {
        for (const std::size_t n : {std::size_t{4096}, std::size_t{65536}, std::size_t{262144}}) {
            if (method == "neighbour_lists" && n > kAllPairsLimit)
                continue;
            for (const auto& [scene, spacing, speed] :
                 {std::tuple{"dense", 1.0, 0.0}, std::tuple{"agitated", 1.05, 2.0}}) {
                const auto name = "dem_step/" + method + "/" + scene + "/" + std::to_string(n);
                benchmark::RegisterBenchmark(
                    name.c_str(),
                    [=](benchmark::State& state) { dem_step(state, method, n, spacing, speed); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
        }
    }
}

}  // namespace
}  // namespace viper::bench

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    viper::bench::register_all();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
