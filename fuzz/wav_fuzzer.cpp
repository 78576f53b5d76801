// wav_fuzzer.cpp — libFuzzer target for parse_wav, the reader of the WAV files that FileSpeech
// (`viper view --speech-file`, tests, demos) hands to the recogniser (libcompute/steering/speech/
// wav.hpp). The speech library refuses with its own SpeechError, so that it needs nothing of the
// runtime; that is this reader's expected refusal. A file it accepts must hold no more samples
// than it has bytes after the smallest header (12 + 8 + 16 + 8).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/steering/speech/wav.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace speech = viper::steering::speech;
    viper::fuzz::expect_success_or_error([&] {
        try {
            const auto samples =
                speech::parse_wav(std::as_bytes(std::span(data, size)), "fuzz.wav");
            if (size < 44 || samples.size() * 2 > size - 44) {
                std::fprintf(stderr, "fuzz: FINDING: %zu samples read from %zu bytes\n",
                             samples.size(), size);
                std::abort();
            }
        } catch (const speech::SpeechError&) {
            // The expected refusal.
        }
    });
    return 0;
}
