// viewer_benchmark — frame time of the rigid-body renderer vs the number of spheres, for each
// visual feature (the structure of thesis table 2, §8), and the cost of one upload.
//
//   xvfb-run -a build/release/bin/viewer_benchmark --benchmark_counters_tabular=true
//
// Scene: bench::lattice_scene (spheres R = 0.5 on a simple-cubic lattice of spacing 1.05 in a box
// of six walls), seen whole by fit_camera, rendered offscreen at 1920×1080 like the thesis.
// Features: none (ray-cast impostors + deferred lighting only), shadows (shadow maps of both
// lights, 3×3 PCF), environment (sky box + reflections), ssao (16 samples + separable blur), all
// (those and texture, planes, overlay, halo — nothing is selected, so the halo costs nothing).
// Each iteration renders one frame and waits for it (glFinish); the data does not change between
// frames, so nothing is uploaded: upload/N measures that separately (the only O(N) CPU work per
// changed frame). Counters: ms_per_frame, fps.
// fluid/N: the SPH fluid renderer (thesis §7.2) on a dam-break column of N particles at rest
// (sph::build_dam_break, a × 2a × a, s = 5 mm) in its tank, seen whole: "spheres" draws the
// particles as spheres (effect fluid off), "fluid" the splat + bounds + ray march alone, "all"
// with shadows, environment and the rest. Counter slices: the frustum grid's depth.
// Under llvmpipe (Xvfb) the GPU is the CPU: the machine is shared, compare within one run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "bench_scenes.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "viewer/renderer.hpp"
#include "viewer/window.hpp"

namespace viper::viewer {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

struct Context {
    Window window{{.width = 64, .height = 64, .title = "viper benchmark", .visible = false}};
    Renderer renderer;
};

Context& context() {
    static Context instance;
    return instance;
}

// One scene per size, built once for all features.
const DataSet& scene(std::size_t n) {
    static std::size_t built = 0;
    static std::unique_ptr<DataSets> sets;
    if (built != n) {
        sets = std::make_unique<DataSets>(bench::lattice_scene(n, 1.05, 0.0));
        built = n;
    }
    return sets->active();
}

// Renders `set` whole (fit_camera) with `effects` once per iteration, each frame waited for:
// counters ms_per_frame and fps.
void time_frames(benchmark::State& state, const DataSet& set, const char* effects) {
    auto& c = context();
    c.renderer.set_scene_box(scene_box(set));
    RenderSettings settings;
    settings.effects = parse_effects(effects);
    c.renderer.upload(set, settings);
    const Camera camera = fit_camera(c.renderer.scene_box(), float(kWidth) / float(kHeight));
    c.renderer.render(camera, settings, kWidth, kHeight);  // warm-up: shader JIT, targets
    c.renderer.finish();
    double seconds = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        c.renderer.render(camera, settings, kWidth, kHeight);
        if (settings.effects.overlay)
            c.renderer.draw_overlay({"FPS 00.0", "STEPS/S 0"});
        c.renderer.finish();
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(elapsed);
        seconds += elapsed;
    }
    const double per_frame = seconds / double(state.iterations());
    state.counters["ms_per_frame"] = 1e3 * per_frame;
    state.counters["fps"] = 1.0 / per_frame;
}

void frame(benchmark::State& state, const char* effects) {
    time_frames(state, scene(std::size_t(state.range(0))), effects);
    state.counters["spheres"] = double(context().renderer.stats().spheres);
}

// A dam-break column of `cells` × 2 `cells` × `cells` lattice spacings, built once per size.
const DataSet& fluid_scene(int cells) {
    static int built = 0;
    static std::unique_ptr<DataSet> set;
    if (built != cells) {
        sph::DamBreakSpec spec;
        spec.column_width = cells * spec.spacing;
        spec.depth = spec.column_width;
        spec.tank_length = 3 * spec.column_width;
        spec.tank_height = 2.5 * spec.column_width;
        set = std::make_unique<DataSet>("dam break");
        sph::build_dam_break(*set, spec);
        built = cells;
    }
    return *set;
}

void fluid(benchmark::State& state, const char* effects) {
    const DataSet& set = fluid_scene(int(state.range(0)));
    time_frames(state, set, effects);
    state.counters["particles"] = double(set.group(sph::kFluid).size());
    state.counters["slices"] = double(context().renderer.stats().fluid_grid.z);
}

// Columns of 20, 32, 50 and 64 spacings: 16 000, 65 536, 250 000 and 524 288 particles.
void fluid_sizes(benchmark::internal::Benchmark* b) {
    for (long cells : {20L, 32L, 50L, 64L})
        b->Arg(cells);
    b->Iterations(3);
    b->UseManualTime()->Unit(benchmark::kMillisecond);
}

void upload(benchmark::State& state) {
    auto& c = context();
    const DataSet& set = scene(std::size_t(state.range(0)));
    for (auto _ : state) {
        RenderSettings settings;
        settings.colouring = {"velocity", 0.f, 1.f};
        c.renderer.upload(set, settings);
        c.renderer.finish();
    }
    state.counters["MB"] = double(c.renderer.stats().uploaded_bytes) / 1e6;
}

// Few iterations: a 1M-sphere frame takes seconds under llvmpipe.
void sizes(benchmark::internal::Benchmark* b) {
    for (long n : {4096L, 16384L, 65536L, 262144L, 1048576L})
        b->Arg(n);
    b->Iterations(3);
    b->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(frame, none, "none")->Apply(sizes);
BENCHMARK_CAPTURE(frame, shadows, "shadows")->Apply(sizes);
BENCHMARK_CAPTURE(frame, environment, "environment")->Apply(sizes);
BENCHMARK_CAPTURE(frame, ssao, "ssao")->Apply(sizes);
BENCHMARK_CAPTURE(frame, all, "all")->Apply(sizes);
BENCHMARK_CAPTURE(fluid, spheres, "none")->Apply(fluid_sizes);
BENCHMARK_CAPTURE(fluid, fluid, "fluid")->Apply(fluid_sizes);
BENCHMARK_CAPTURE(fluid, all, "all")->Apply(fluid_sizes);
BENCHMARK(upload)->Arg(65536)->Arg(1048576)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace viper::viewer

BENCHMARK_MAIN();
