// scene_fuzzer.cpp — libFuzzer target for the scene reader: parse_scene on arbitrary text, for
// every simulator it dispatches to (DEM, SPH, LabSphere data sets are all read through it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/simulators/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    viper::fuzz::expect_success_or_error(
        [&] { static_cast<void>(viper::scene::parse_scene(json, "fuzz.json")); });
    return 0;
}
