// steering_fuzzer.cpp — libFuzzer target for the two readers of steering input: the phrase
// parser (typed in a console, sent by a script or a recogniser) and the command log that
// `viper run --replay` reads. The first byte picks the reader, the rest is its text; phrases
// are parsed against the vocabulary of a DEM data set, so names resolve as they do in a run.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/steering/language.hpp"
#include "libcompute/steering/record.hpp"

namespace {

const viper::steering::Vocabulary& dem_words() {
    static const viper::steering::Vocabulary words = [] {
        viper::DataSets sets;
        viper::dem::make_dem_data_set(sets.add("lab"), {});
        return viper::steering::vocabulary_of(sets);
    }();
    return words;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
    if (data[0] % 2 == 0) {
        viper::fuzz::expect_success_or_error(
            [&] { static_cast<void>(viper::steering::parse(text, dem_words(), {.seed = 1})); });
    } else {
        viper::fuzz::expect_success_or_error(
            [&] { static_cast<void>(viper::steering::parse_command_log(text, "log")); });
    }
    return 0;
}
