// particle_file_fuzzer.cpp — libFuzzer target for the from_file generator's reader:
// parse_particle_file on arbitrary text, in each of the four formats (the first byte picks it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/simulators/scene/particle_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using viper::scene::ParticleFileFormat;
    constexpr ParticleFileFormat kFormats[] = {
        ParticleFileFormat::LammpsData, ParticleFileFormat::LammpsDump,
        ParticleFileFormat::ExtendedXyz, ParticleFileFormat::Csv};
    if (size == 0) {
        return 0;
    }
    const ParticleFileFormat format = kFormats[data[0] % 4];
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    viper::fuzz::expect_success_or_error([&] {
        static_cast<void>(viper::scene::parse_particle_file(text, "fuzz.particles", format));
    });
    return 0;
}
