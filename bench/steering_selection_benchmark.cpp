// steering_selection_benchmark — a filtered selection (thesis §6.1) over a million spheres.
//
// Goal (issue 15): under 20 ms for 1M spheres on the CI machine. The spheres' attributes are
// random and in random memory order (no spatial or value sorting helps the scan), four
// materials; each case runs select on the data model exactly as the Session's command does.
//
//   steering_selection_benchmark --benchmark_repetitions=10 --benchmark_report_aggregates_only
// and read the median rows. AddSixteenAmongAMillion times add objects (§6.6) next to them: the
// uniform grid of placement.cpp, built per command, against 16 × N distance tests of a brute
// force placement.
#include <benchmark/benchmark.h>

// The commands are written with designated initializers naming only what a phrase sets; GCC 12
// warns (-Wmissing-field-initializers) for every omitted member of class type even though each
// has a default member initializer.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <cstdint>
#include <random>

#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/steering/operations.hpp"

namespace {

using namespace viper;

constexpr std::size_t kSpheres = 1'000'000;

// 1M spheres with random radius, velocity and material, filled through the attributes' spans
// (dem::add_sphere per sphere would dominate the set-up).
DataSet& make_spheres(DataSets& sets) {
    dem::StepParameters domain;
    domain.domain_min = {0, 0, 0};
    domain.domain_max = {100, 100, 100};
    auto& s = dem::make_dem_data_set(sets.add("bench"), domain);
    for (int m = 0; m < 4; ++m)
        dem::add_material(s, {float(500 + 300 * m), 1e5f, 0, 0, 0.1f * float(m)});
    auto& g = s.group(dem::kSpheres);
    g.add_objects(kSpheres);
    std::mt19937_64 random(1);
    const auto u = [&random] { return float(double(random() >> 11) * 0x1.0p-53); };
    auto radius = g.attribute("radius").values<float>();
    auto velocity = g.attribute("velocity").values<Float3>();
    auto position = g.attribute("position").values<Float3>();
    auto material = g.attribute("material").values<std::uint32_t>();
    for (std::size_t i = 0; i < kSpheres; ++i) {
        radius[i] = 0.2f + 0.3f * u();
        velocity[i] = Float3{10 * u() - 5, 10 * u() - 5, 10 * u() - 5};
        position[i] = Float3{100 * u(), 100 * u(), 100 * u()};
        material[i] = static_cast<std::uint32_t>(random() % 4);
    }
    return s;
}

DataSet& spheres() {
    static DataSets sets;
    static DataSet& set = make_spheres(sets);
    return set;
}

void run(benchmark::State& state, const steering::Select& select) {
    DataSet& set = spheres();
    steering::OperationState operations;
    for (auto _ : state) {
        auto applied = steering::apply_to_data(set, select, operations);
        benchmark::DoNotOptimize(applied);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSpheres));
}

using steering::Comparison;
using steering::Filter;
using steering::Select;
using steering::Target;

// "select all spheres with velocity larger than five": a magnitude, about half match.
void SelectAllByVelocityMagnitude(benchmark::State& state) {
    run(state, Select{.type = "sphere",
                      .filter = Filter{Target::Attribute, "velocity", -1, Comparison::Larger, 5}});
}
// "select sixteen spheres with radius smaller than 0.3": the first 16 of a third.
void SelectSixteenByRadius(benchmark::State& state) {
    run(state, Select{.type = "sphere",
                      .count = 16,
                      .filter = Filter{Target::Attribute, "radius", -1, Comparison::Smaller, 0.3}});
}
// "select all spheres with position dot x larger than fifty".
void SelectAllByPositionX(benchmark::State& state) {
    run(state, Select{.type = "sphere",
                      .filter = Filter{Target::Attribute, "position", 0, Comparison::Larger, 50}});
}
// "select all spheres with density larger than 1000": through the material index.
void SelectAllByMaterialDensity(benchmark::State& state) {
    run(state, Select{.type = "sphere",
                      .filter = Filter{Target::MaterialAttribute, "density", -1, Comparison::Larger,
                                       1000}});
}
// "select 1000 random spheres with velocity larger than five".
void SelectThousandRandom(benchmark::State& state) {
    run(state, Select{.type = "sphere",
                      .count = 1000,
                      .random = true,
                      .seed = 7,
                      .filter = Filter{Target::Attribute, "velocity", -1, Comparison::Larger, 5}});
}

// "add sixteen spheres" to a million (each command adds 16 more: the set grows by 16 per
// iteration, which changes nothing measurable).
void AddSixteenAmongAMillion(benchmark::State& state) {
    static DataSets sets;
    static DataSet& set = make_spheres(sets);
    steering::OperationState operations;
    std::uint64_t seed = 0;
    for (auto _ : state) {
        auto applied = steering::apply_to_data(
            set, steering::AddObjects{.type = "sphere", .count = 16, .seed = ++seed}, operations);
        benchmark::DoNotOptimize(applied);
    }
}

BENCHMARK(SelectAllByVelocityMagnitude)->Unit(benchmark::kMillisecond);
BENCHMARK(SelectSixteenByRadius)->Unit(benchmark::kMillisecond);
BENCHMARK(SelectAllByPositionX)->Unit(benchmark::kMillisecond);
BENCHMARK(SelectAllByMaterialDensity)->Unit(benchmark::kMillisecond);
BENCHMARK(SelectThousandRandom)->Unit(benchmark::kMillisecond);
BENCHMARK(AddSixteenAmongAMillion)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
