// steering_language_benchmark — what parsing a phrase of the command language costs (issue 15
// §1, "parse time per phrase"): a typed line or a recognised utterance goes through parse()
// once, between the input thread and the session's queue.
//
//   build/ci/bin/steering_language_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true   (one line)
//
// Cases, all against the vocabulary of a real DEM data set (two data sets, spheres and walls):
//   parse_mix:        a mix of 24 phrases of every kind (lifecycle, selection with filters,
//                     modifications with number words, percent, vectors, errors with "did you
//                     mean"), one phrase per iteration: the time per phrase
//   parse_short:      "pause"
//   parse_filtered:   "select sixteen random spheres with velocity dot y smaller than minus one
//                     point five"
//   parse_error:      "select 16 spheres with radus larger than 1" (the did-you-mean path)
//   vocabulary_of:    the vocabulary of the data sets (done once per data set switch)
//   jsgf:             the recogniser's grammar (done once per vocabulary)
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

DataSets dem_sets() {
    DataSets sets;
    for (const char* name : {"pour", "drop"}) {
        auto& set = dem::make_dem_data_set(sets.add(name));
        dem::add_material(set, {});
        dem::add_sphere(set, {.position = {0, 1, 0}});
        dem::add_box_walls(set, {-1, -1, -1}, {1, 1, 1});
    }
    return sets;
}

const std::vector<std::string> kMix = {
    "start",
    "pause",
    "step ten times",
    "reset",
    "switch to data set drop",
    "select none",
    "select all spheres",
    "select sixteen of the spheres with radius larger than zero point one",
    "select 100 random spheres with velocity dot y smaller than -1",
    "select all spheres with material density equal to 1000",
    "double the time step",
    "set gravity to 0, -9.81, 0",
    "set gravity dot y to minus two thousand and twelve point five",
    "increase the time step by 10 percent",
    "add 2 to velocity dot y",
    "multiply the material friction by 2",
    "add ten spheres",
    "remove selected",
    "visualize velocity from 0 to 2",
    "freeze gravity",
    "gravity follows camera off",
    "fine tune gravity",
    "print the time step",
    "select 16 spheres with radus larger than 1",
};

void parse_mix(benchmark::State& state) {
    const Vocabulary words = vocabulary_of(dem_sets());
    std::size_t i = 0, commands = 0;
    for (auto _ : state) {
        const ParseResult r = parse(kMix[i], words, {.seed = 1});
        commands += r.command ? 1 : 0;
        benchmark::DoNotOptimize(r);
        i = (i + 1) % kMix.size();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    state.counters["commands"] = static_cast<double>(commands);
}
BENCHMARK(parse_mix);

void parse_one(benchmark::State& state, const char* phrase) {
    const Vocabulary words = vocabulary_of(dem_sets());
    for (auto _ : state)
        benchmark::DoNotOptimize(parse(phrase, words, {.seed = 1}));
}
BENCHMARK_CAPTURE(parse_one, short, "pause");
BENCHMARK_CAPTURE(parse_one, filtered,
                  "select sixteen random spheres with velocity dot y smaller than minus one "
                  "point five");
BENCHMARK_CAPTURE(parse_one, error, "select 16 spheres with radus larger than 1");

void vocabulary(benchmark::State& state) {
    const DataSets sets = dem_sets();
    for (auto _ : state)
        benchmark::DoNotOptimize(vocabulary_of(sets));
}
BENCHMARK(vocabulary)->Name("vocabulary_of");

void grammar(benchmark::State& state) {
    const Vocabulary words = vocabulary_of(dem_sets());
    for (auto _ : state)
        benchmark::DoNotOptimize(jsgf(words));
}
BENCHMARK(grammar)->Name("jsgf");

}  // namespace
}  // namespace viper::steering

BENCHMARK_MAIN();
