// checkpoint_fuzzer.cpp — libFuzzer target for the checkpoint reader (deserialize_checkpoint).
//
// Each input is read twice: as it is, and with the header's payload size and checksum made to
// match its payload. Without the second read nearly every mutation would stop at the checksum,
// and the payload parser behind it would hardly be fuzzed.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"

namespace {

// FNV-1a 64, the checksum of the format (libcompute/simulators/output/checkpoint.hpp).
std::uint64_t fnv1a64(std::span<const std::byte> bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const std::byte b : bytes) {
        hash = (hash ^ static_cast<std::uint8_t>(b)) * 0x100000001b3ULL;
    }
    return hash;
}

void read(std::span<const std::byte> bytes) {
    viper::fuzz::expect_success_or_error(
        [&] { static_cast<void>(viper::output::deserialize_checkpoint(bytes, "fuzz.ckp")); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    read(bytes);
    constexpr std::size_t header = viper::output::kCheckpointHeaderSize;
    if (size >= header) {
        std::vector<std::byte> repaired(bytes.begin(), bytes.end());
        const std::uint64_t payload_size = size - header;
        const std::uint64_t checksum = fnv1a64(bytes.subspan(header));
        std::memcpy(repaired.data() + 16, &payload_size, sizeof payload_size);
        std::memcpy(repaired.data() + 24, &checksum, sizeof checksum);
        read(repaired);
    }
    return 0;
}
