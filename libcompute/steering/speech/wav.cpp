// wav.cpp — the WAV reader and writer of wav.hpp (RIFF/WAVE, Microsoft's multimedia file format:
// a 12-byte 'RIFF' size 'WAVE' header, then chunks of a 4-byte id, a 4-byte little-endian size
// and that many bytes, padded to an even size).
#include "libcompute/steering/speech/wav.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace viper::steering::speech {
namespace {

// The caller has checked that the bytes are there.
std::uint32_t le32(std::span<const std::byte> bytes, std::size_t at) {
    return std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8 |
           std::uint32_t(bytes[at + 2]) << 16 | std::uint32_t(bytes[at + 3]) << 24;
}
std::uint16_t le16(std::span<const std::byte> bytes, std::size_t at) {
    return std::uint16_t(std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8);
}
// A chunk id as errors show it: unprintable bytes as '?'.
std::string tag(std::span<const std::byte> bytes, std::size_t at) {
    std::string text;
    for (std::size_t i = at; i < at + 4; ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        text += std::isprint(c) ? char(c) : '?';
    }
    return text;
}

constexpr std::uint16_t kFormatPcm = 1;
constexpr std::uint16_t kFormatExtensible = 0xFFFE;
// WAVE_FORMAT_EXTENSIBLE's sub-format KSDATAFORMAT_SUBTYPE_PCM, as its bytes lie in the file.
constexpr std::array<std::uint8_t, 16> kSubtypePcm = {
    0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};
constexpr const char* kConvert =
    " (16 kHz mono 16-bit PCM: sox in.wav -r 16000 -c 1 -b 16 out.wav)";

}  // namespace

std::vector<std::int16_t> parse_wav(std::span<const std::byte> bytes, std::string_view name) {
    const std::string file(name);
    auto fail = [&](const std::string& what) -> SpeechError {
        return SpeechError(file + ": " + what);
    };
    auto need = [&](const char* field, std::uint32_t value, std::uint32_t wanted,
                    const char* unit) {
        if (value != wanted) {
            throw fail(std::string(field) + " is " + std::to_string(value) + unit + "; need " +
                       std::to_string(wanted) + unit + kConvert);
        }
    };
    if (bytes.size() > kMaxWavBytes) {
        throw fail("file size is " + std::to_string(bytes.size()) + " bytes; at most " +
                   std::to_string(kMaxWavBytes) + " are read");
    }
    if (bytes.size() < 12 || tag(bytes, 0) != "RIFF" || tag(bytes, 8) != "WAVE") {
        throw fail("not a RIFF/WAVE file (no 'RIFF' ... 'WAVE' header)");
    }
    // The RIFF size counts from byte 8: the 'WAVE' tag, then the chunks.
    const std::uint64_t riff_size = le32(bytes, 4);
    if (riff_size < 4) {
        throw fail("RIFF chunk size is " + std::to_string(riff_size) +
                   " bytes; need at least 4 (the 'WAVE' tag)");
    }
    if (riff_size > bytes.size() - 8) {
        throw fail("RIFF chunk size is " + std::to_string(riff_size) + " bytes; the file holds " +
                   std::to_string(bytes.size() - 8) + " after the header");
    }
    const std::size_t end = std::size_t(riff_size) + 8;
    bool have_format = false;
    for (std::size_t at = 12; at < end;) {
        if (end - at < 8) {
            throw fail("truncated chunk header at byte " + std::to_string(at) + " (" +
                       std::to_string(end - at) + " bytes left of the RIFF chunk; a header is 8)");
        }
        const std::string id = tag(bytes, at);
        const std::uint64_t size = le32(bytes, at + 4);
        const std::size_t body = at + 8;
        if (size > end - body) {
            throw fail("'" + id + "' chunk size is " + std::to_string(size) + " bytes; only " +
                       std::to_string(end - body) + " remain in the RIFF chunk");
        }
        if (id == "fmt ") {
            if (have_format) {
                throw fail("second 'fmt ' chunk");
            }
            if (size < 16) {
                throw fail("'fmt ' chunk size is " + std::to_string(size) + " bytes; need 16");
            }
            std::uint16_t format = le16(bytes, body);
            if (format == kFormatExtensible) {
                // 16 bytes as plain PCM's, the extension's size, valid bits, channel mask and
                // the sub-format, which says what the samples are.
                if (size < 40) {
                    throw fail("'fmt ' chunk size is " + std::to_string(size) +
                               " bytes; need 40 for WAVE_FORMAT_EXTENSIBLE");
                }
                need("valid bits per sample", le16(bytes, body + 18), 16, "");
                if (!std::equal(kSubtypePcm.begin(), kSubtypePcm.end(), bytes.begin() + body + 24,
                                [](std::uint8_t want, std::byte got) {
                                    return std::uint8_t(got) == want;
                                })) {
                    throw fail(
                        "sub-format of WAVE_FORMAT_EXTENSIBLE is not PCM "
                        "(KSDATAFORMAT_SUBTYPE_PCM)" +
                        std::string(kConvert));
                }
                format = kFormatPcm;
            }
            need("audio format", format, kFormatPcm, " (PCM)");
            need("channels", le16(bytes, body + 2), 1, "");
            need("sample rate", le32(bytes, body + 4), kSampleRate, " Hz");
            need("bits per sample", le16(bytes, body + 14), 16, "");
            need("block align", le16(bytes, body + 12), 2, " bytes");
            need("byte rate", le32(bytes, body + 8), 2 * kSampleRate, " bytes/s");
            have_format = true;
        } else if (id == "data") {
            if (!have_format) {
                throw fail("'data' chunk before the 'fmt ' chunk");
            }
            if (size % 2 != 0) {
                throw fail("'data' chunk size is " + std::to_string(size) +
                           " bytes; need a whole number of 2-byte samples");
            }
            // size ≤ end - body ≤ bytes.size(): the allocation is bounded by the input.
            std::vector<std::int16_t> samples(size / 2);
            for (std::size_t i = 0; i < samples.size(); ++i) {
                samples[i] = std::int16_t(le16(bytes, body + 2 * i));
            }
            return samples;
        }
        // Chunks are padded to even sizes; a pad byte past the RIFF chunk ends the loop.
        at = body + std::size_t(size) + (size % 2);
    }
    throw fail(have_format ? "no 'data' chunk" : "no 'fmt ' chunk");
}

std::vector<std::int16_t> read_wav(const std::filesystem::path& path) {
    // Checked before opening: opening a FIFO would wait for a writer.
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status)) {
        throw SpeechError(path.string() + ": cannot open: " +
                          (error ? error.message() : std::string("no such file")));
    }
    if (!std::filesystem::is_regular_file(status)) {
        throw SpeechError(path.string() + ": cannot open: not a regular file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw SpeechError(path.string() + ": cannot open: " + std::strerror(errno));
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) {
        throw SpeechError(path.string() + ": cannot tell its size");
    }
    if (std::uint64_t(size) > kMaxWavBytes) {
        throw SpeechError(path.string() + ": file size is " + std::to_string(size) +
                          " bytes; at most " + std::to_string(kMaxWavBytes) + " are read");
    }
    std::vector<std::byte> bytes(static_cast<std::size_t>(size));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), size);
    if (!in) {
        throw SpeechError(path.string() + ": cannot read " + std::to_string(size) + " bytes");
    }
    return parse_wav(bytes, path.string());
}

void write_wav(const std::filesystem::path& path, std::span<const std::int16_t> samples) {
    // The RIFF size (36 + data) must fit 32 bits.
    if (samples.size() > (std::uint64_t(0xFFFFFFFF) - 36) / 2) {
        throw SpeechError(path.string() + ": " + std::to_string(samples.size()) +
                          " samples do not fit a WAV file");
    }
    std::string bytes;
    auto put16 = [&](std::uint32_t v) {
        bytes += char(v & 0xFF);
        bytes += char((v >> 8) & 0xFF);
    };
    auto put32 = [&](std::uint32_t v) {
        put16(v & 0xFFFF);
        put16(v >> 16);
    };
    const auto data_size = std::uint32_t(samples.size() * 2);
    bytes += "RIFF";
    put32(36 + data_size);
    bytes += "WAVEfmt ";
    put32(16);
    put16(kFormatPcm);
    put16(1);  // mono
    put32(kSampleRate);
    put32(2 * kSampleRate);
    put16(2);
    put16(16);
    bytes += "data";
    put32(data_size);
    for (std::int16_t sample : samples) {
        put16(std::uint16_t(sample));
    }
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) {
        throw SpeechError(path.string() + ": cannot write");
    }
}

}  // namespace viper::steering::speech
