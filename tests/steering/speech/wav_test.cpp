// wav_test.cpp — the WAV reader of the speech inputs (wav.hpp) against hostile files: every size
// checked against the bytes there are, chunks skipped with their pad byte, every field of the
// format checked, and each refusal naming the file and the field. Expected samples are the
// little-endian 16-bit values the builder below wrote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "libcompute/steering/speech/speech.hpp"  // speech.hpp's users still get the reader

namespace viper::steering::speech {
namespace {

using ::testing::HasSubstr;

void put(std::vector<std::byte>& b, std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i)
        b.push_back(std::byte((v >> (8 * i)) & 0xFF));
}
void put_tag(std::vector<std::byte>& b, const char* t) {
    for (int i = 0; i < 4; ++i)
        b.push_back(std::byte(t[i]));
}

// A canonical 44-byte-header PCM WAV file, with fields to spoil.
struct Wav {
    std::uint16_t format = 1, channels = 1, bits = 16, block_align = 2;
    std::uint32_t rate = 16000, byte_rate = 32000;
    std::vector<std::int16_t> samples = {1, -2, 300, -32768, 32767};
    std::vector<std::byte> bytes() const {
        std::vector<std::byte> b;
        const auto data = std::uint32_t(samples.size() * 2);
        put_tag(b, "RIFF");
        put(b, 36 + data, 4);
        put_tag(b, "WAVE");
        put_tag(b, "fmt ");
        put(b, 16, 4);
        put(b, format, 2);
        put(b, channels, 2);
        put(b, rate, 4);
        put(b, byte_rate, 4);
        put(b, block_align, 2);
        put(b, bits, 2);
        put_tag(b, "data");
        put(b, data, 4);
        for (std::int16_t s : samples)
            put(b, std::uint16_t(s), 2);
        return b;
    }
};

// A RIFF/WAVE file of the given chunks (each an id and a body, padded when odd unless `pad` is
// false), its RIFF size right.
struct Chunk {
    const char* id;
    std::vector<std::byte> body;
    bool pad = true;
};
std::vector<std::byte> riff(const std::vector<Chunk>& chunks) {
    std::vector<std::byte> b;
    put_tag(b, "RIFF");
    put(b, 0, 4);
    put_tag(b, "WAVE");
    for (const Chunk& c : chunks) {
        put_tag(b, c.id);
        put(b, std::uint32_t(c.body.size()), 4);
        b.insert(b.end(), c.body.begin(), c.body.end());
        if (c.pad && c.body.size() % 2 != 0)
            b.push_back(std::byte(0));
    }
    const auto size = std::uint32_t(b.size() - 8);
    for (int i = 0; i < 4; ++i)
        b[std::size_t(4 + i)] = std::byte((size >> (8 * i)) & 0xFF);
    return b;
}
// The body of a chunk: the bytes of a whole Wav from `from` to `to`.
std::vector<std::byte> part(const std::vector<std::byte>& bytes, std::size_t from, std::size_t to) {
    return {bytes.begin() + std::ptrdiff_t(from), bytes.begin() + std::ptrdiff_t(to)};
}
const std::vector<std::byte> kPlain = Wav{}.bytes();
const std::vector<std::byte> kFmt = part(kPlain, 20, 36);   // the 16 bytes of plain PCM
const std::vector<std::byte> kData = part(kPlain, 44, 54);  // Wav{}.samples
std::vector<std::byte> bytes_of(const std::string& text) {
    std::vector<std::byte> b;
    for (char c : text)
        b.push_back(std::byte(c));
    return b;
}

// A WAVE_FORMAT_EXTENSIBLE 'fmt ' body (40 bytes): plain PCM's 16, then cbSize 22, valid bits,
// the channel mask and the sub-format GUID, whose first two bytes are the format tag.
std::vector<std::byte> extensible(std::uint16_t sub_format, std::uint16_t valid_bits = 16) {
    std::vector<std::byte> b = kFmt;
    b[0] = std::byte(0xFE);
    b[1] = std::byte(0xFF);
    put(b, 22, 2);
    put(b, valid_bits, 2);
    put(b, 0x4, 4);  // front centre
    put(b, sub_format, 2);
    for (std::uint8_t tail :
         {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71})
        b.push_back(std::byte(tail));
    return b;
}

std::string error_of(const std::vector<std::byte>& bytes) {
    try {
        parse_wav(bytes, "x.wav");
    } catch (const SpeechError& e) {
        return e.what();
    }
    return "no error";
}

std::string read_error(const std::filesystem::path& path) {
    try {
        read_wav(path);
    } catch (const SpeechError& e) {
        return e.what();
    }
    return "no error";
}

class SpeechWavFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("viper_wav_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(SpeechWavFiles, ReadsWhatWriteWavWrote) {
    const std::vector<std::int16_t> samples = {0, 1, -1, 12345, -32768, 32767};
    const auto path = dir_ / "roundtrip.wav";
    write_wav(path, samples);
    EXPECT_EQ(std::filesystem::file_size(path), 44u + 2 * samples.size());
    EXPECT_EQ(read_wav(path), samples);
    EXPECT_EQ(parse_wav(Wav{}.bytes(), "x.wav"), Wav{}.samples);
}

TEST(SpeechWav, RefusesOtherFormatsNamingTheField) {
    Wav stereo;
    stereo.channels = 2;
    EXPECT_THAT(error_of(stereo.bytes()), HasSubstr("x.wav: channels is 2; need 1"));
    Wav cd;
    cd.rate = 22050;
    EXPECT_THAT(error_of(cd.bytes()), HasSubstr("x.wav: sample rate is 22050 Hz; need 16000 Hz"));
    Wav eight;
    eight.bits = 8;
    EXPECT_THAT(error_of(eight.bytes()), HasSubstr("bits per sample is 8; need 16"));
    Wav fl;
    fl.format = 3;
    EXPECT_THAT(error_of(fl.bytes()), HasSubstr("audio format is 3 (PCM); need 1 (PCM)"));
    Wav align;
    align.block_align = 4;
    EXPECT_THAT(error_of(align.bytes()), HasSubstr("block align is 4 bytes; need 2 bytes"));
    Wav rate;
    rate.byte_rate = 16000;
    EXPECT_THAT(error_of(rate.bytes()),
                HasSubstr("byte rate is 16000 bytes/s; need 32000 bytes/s"));
}

TEST(SpeechWav, RefusesHostileSizes) {
    auto bytes = Wav{}.bytes();
    EXPECT_THAT(error_of({bytes.begin(), bytes.begin() + 8}), HasSubstr("not a RIFF/WAVE file"));
    auto riff = bytes;
    riff[4] = std::byte(0xFF);  // RIFF size beyond the file
    riff[5] = std::byte(0xFF);
    EXPECT_THAT(error_of(riff), HasSubstr("RIFF chunk size is 65535 bytes; the file holds 46"));
    auto data = bytes;
    data[40] = std::byte(0xF0);  // data size beyond the RIFF chunk
    EXPECT_THAT(error_of(data), HasSubstr("'data' chunk size is 240 bytes; only 10 remain"));
    auto odd = bytes;
    odd[40] = std::byte(9);  // an odd number of bytes: no whole samples
    odd[4] = std::byte(36 + 10);
    EXPECT_THAT(error_of(odd), HasSubstr("'data' chunk size is 9 bytes; need a whole number"));
    auto fmt = bytes;
    fmt[16] = std::byte(8);  // fmt chunk too short
    EXPECT_THAT(error_of(fmt), HasSubstr("'fmt ' chunk size is 8 bytes; need 16"));
    auto swapped = bytes;  // data before fmt
    std::copy_n("data", 4, reinterpret_cast<char*>(&swapped[12]));
    EXPECT_THAT(error_of(swapped), HasSubstr("'data' chunk before the 'fmt ' chunk"));
    EXPECT_THAT(error_of({bytes.begin(), bytes.begin() + 36}), HasSubstr("RIFF chunk size"));
}

// A data size of 4 GiB − 1 in a 54-byte file is refused by its size, before 2 GiB of samples
// are allocated for it.
TEST(SpeechWav, RefusesAHugeDataSizeBeforeAllocating) {
    auto bytes = Wav{}.bytes();
    for (int i = 40; i < 44; ++i)
        bytes[std::size_t(i)] = std::byte(0xFF);
    EXPECT_THAT(error_of(bytes),
                HasSubstr("x.wav: 'data' chunk size is 4294967295 bytes; only 10 remain"));
}

// Every prefix of a valid file is refused, with its RIFF size as it was (then beyond the file)
// and repaired to the prefix (then a chunk is cut short): never read past the bytes given.
TEST(SpeechWav, RefusesEveryTruncation) {
    const auto bytes = Wav{}.bytes();
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        std::vector<std::byte> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(n));
        EXPECT_THAT(error_of(cut), HasSubstr("x.wav: ")) << n << " bytes";
        if (n >= 12) {
            const auto size = std::uint32_t(n - 8);
            for (int i = 0; i < 4; ++i)
                cut[std::size_t(4 + i)] = std::byte((size >> (8 * i)) & 0xFF);
            EXPECT_NE(error_of(cut), "no error") << n << " bytes, RIFF size repaired";
        }
    }
}

TEST(SpeechWav, NamesTheProblemOfASmallRiffOrAShortChunkHeader) {
    auto tiny = Wav{}.bytes();
    tiny[4] = std::byte(2);  // less than the 'WAVE' tag
    EXPECT_THAT(error_of(tiny), HasSubstr("RIFF chunk size is 2 bytes; need at least 4"));
    auto five = riff({{"fmt ", kFmt}});
    for (int i = 0; i < 5; ++i)
        five.push_back(std::byte('x'));
    five[4] = std::byte(five.size() - 8);
    EXPECT_THAT(error_of(five), HasSubstr("truncated chunk header at byte 36 (5 bytes left"));
    EXPECT_THAT(error_of(riff({{"fmt ", kFmt}})), HasSubstr("x.wav: no 'data' chunk"));
    EXPECT_THAT(error_of(riff({{"LIST", {}}})), HasSubstr("x.wav: no 'fmt ' chunk"));
    EXPECT_THAT(error_of(riff({{"fmt ", kFmt}, {"fmt ", kFmt}, {"data", kData}})),
                HasSubstr("x.wav: second 'fmt ' chunk"));
}

// RIFF pads each chunk to an even size. An odd-sized chunk before the samples is skipped with
// its pad byte; without the pad the next header is read one byte early and is no 'data' chunk.
TEST(SpeechWav, SkipsOtherChunksWithTheirPadByte) {
    const std::vector<std::int16_t> samples = Wav{}.samples;
    EXPECT_EQ(
        parse_wav(riff({{"fmt ", kFmt}, {"LIST", bytes_of("INFOx")}, {"data", kData}}), "x.wav"),
        samples);
    EXPECT_EQ(
        parse_wav(riff({{"junk", bytes_of("abc")}, {"fmt ", kFmt}, {"data", kData}}), "x.wav"),
        samples);
    EXPECT_NE(error_of(riff({{"fmt ", kFmt}, {"LIST", bytes_of("INFOx"), false}, {"data", kData}})),
              "no error");
    // Chunks after the samples, and a pad byte missing at the very end, do not matter.
    EXPECT_EQ(parse_wav(riff({{"fmt ", kFmt}, {"data", kData}, {"id3 ", bytes_of("abc"), false}}),
                        "x.wav"),
              samples);
    // The first 'data' chunk is the one read.
    EXPECT_EQ(
        parse_wav(riff({{"fmt ", kFmt}, {"data", kData}, {"data", part(kData, 0, 2)}}), "x.wav"),
        samples);
    EXPECT_TRUE(parse_wav(riff({{"fmt ", kFmt}, {"data", {}}}), "x.wav").empty());
}

// WAVE_FORMAT_EXTENSIBLE (sox writes it for some inputs): the sub-format decides, and it must be
// PCM with all 16 bits valid.
TEST(SpeechWav, ReadsExtensiblePcmAndRefusesOtherSubFormats) {
    EXPECT_EQ(parse_wav(riff({{"fmt ", extensible(1)}, {"data", kData}}), "x.wav"), Wav{}.samples);
    EXPECT_THAT(error_of(riff({{"fmt ", extensible(3)}, {"data", kData}})),
                HasSubstr("x.wav: sub-format of WAVE_FORMAT_EXTENSIBLE is not PCM"));
    EXPECT_THAT(error_of(riff({{"fmt ", extensible(1, 12)}, {"data", kData}})),
                HasSubstr("x.wav: valid bits per sample is 12; need 16"));
    auto short_fmt = kFmt;
    short_fmt[0] = std::byte(0xFE);
    short_fmt[1] = std::byte(0xFF);
    EXPECT_THAT(error_of(riff({{"fmt ", short_fmt}, {"data", kData}})),
                HasSubstr("'fmt ' chunk size is 16 bytes; need 40 for WAVE_FORMAT_EXTENSIBLE"));
}

TEST(SpeechWav, ReadWavNamesAMissingFile) {
    EXPECT_THAT(read_error("no/such/file.wav"), HasSubstr("no/such/file.wav: cannot open"));
}

// A folder or a FIFO is refused by its type, before it is opened: opening a FIFO would wait
// for a writer for ever.
TEST_F(SpeechWavFiles, ReadWavRefusesWhatIsNotARegularFile) {
    EXPECT_THAT(read_error(dir_), HasSubstr(dir_.string() + ": cannot open: not a regular file"));
    const auto fifo = dir_ / "fifo.wav";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_THAT(read_error(fifo), HasSubstr(fifo.string() + ": cannot open: not a regular file"));
}

TEST_F(SpeechWavFiles, WriteWavNamesAPathItCannotWrite) {
    const auto path = dir_ / "no_such_folder" / "out.wav";
    try {
        write_wav(path, Wav{}.samples);
        FAIL();
    } catch (const SpeechError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path.string() + ": cannot write"));
    }
}

}  // namespace
}  // namespace viper::steering::speech
