// scene_fuzzer.cpp — libFuzzer target for the scene reader: parse_scene on arbitrary text, for
// every simulator it dispatches to (DEM, SPH, LabSphere data sets are all read through it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace {

// A valid scene may ask for millions of particles and take seconds to build: that is work, not
// a finding. Under a small memory budget such scenes are refused by the estimate (the path the
// fuzzer should reach anyway), so every input stays far below libFuzzer's 10 s and 2 GB limits.
viper::scene::LoadOptions fuzz_options() {
    viper::scene::LoadOptions options;
    options.host_memory_limit = std::uint64_t{64} << 20;
    return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const viper::scene::LoadOptions options = fuzz_options();
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    viper::fuzz::expect_success_or_error(
        [&] { static_cast<void>(viper::scene::parse_scene(json, "fuzz.json", options)); });
    return 0;
}
