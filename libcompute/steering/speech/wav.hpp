// wav.hpp — the WAV files of the speech inputs (docs/speech.md): 16 kHz mono 16-bit PCM, what
// the recogniser's en-us model was trained on. Apart from PocketSphinx (speech.cpp), so that
// the reader, which takes files from outside, is also built and fuzzed without it
// (fuzz/wav_fuzzer.cpp).
//
// The reader is written for a hostile file: the RIFF and chunk sizes are checked against the
// bytes there are before anything is allocated, chunks are skipped with their pad byte, every
// field of the 'fmt ' chunk is checked, and each refusal names the file and the field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace viper::steering::speech {

inline constexpr int kSampleRate = 16000;  // Hz, mono, 16-bit: what the en-us model was trained on
inline constexpr std::size_t kMaxWavBytes = std::size_t(256) << 20;  // over two hours at 16 kHz

// A model that cannot be loaded, a grammar it cannot take, a device that does not open, a WAV
// file that is not 16 kHz mono 16-bit PCM: one line naming the path, word or field.
struct SpeechError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The samples of the first 'data' chunk of a RIFF/WAVE file whose 'fmt ' chunk (before it) says
// PCM (plain or WAVE_FORMAT_EXTENSIBLE), 1 channel, 16000 Hz, 16 bits. Throws SpeechError
// "FILE: FIELD is X; need Y" for any other format, a size beyond the file, a truncated chunk,
// a file over kMaxWavBytes.
std::vector<std::int16_t> read_wav(const std::filesystem::path& path);
// The same from bytes in memory; `name` is what errors call them.
std::vector<std::int16_t> parse_wav(std::span<const std::byte> bytes, std::string_view name);
// A 16 kHz mono 16-bit PCM WAV file of `samples` (44-byte header). Throws SpeechError naming the
// path when it cannot be written or `samples` does not fit a RIFF file.
void write_wav(const std::filesystem::path& path, std::span<const std::int16_t> samples);

}  // namespace viper::steering::speech
