// speech_input_test.cpp — the WAV reader against hostile files, the recogniser's errors, and
// the speech inputs behind SpeechInput (thesis §2.2: an interface, an implementation, a dummy).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "libcompute/steering/speech/speech.hpp"

namespace viper::steering::speech {
namespace {

using ::testing::HasSubstr;

// A canonical 44-byte-header PCM WAV file, with fields to spoil.
struct Wav {
    std::uint16_t format = 1, channels = 1, bits = 16, block_align = 2;
    std::uint32_t rate = 16000, byte_rate = 32000;
    std::vector<std::int16_t> samples = {1, -2, 300, -32768, 32767};
    std::vector<std::byte> bytes() const {
        std::vector<std::byte> b;
        auto put = [&](std::uint32_t v, int n) {
            for (int i = 0; i < n; ++i)
                b.push_back(std::byte((v >> (8 * i)) & 0xFF));
        };
        auto tag = [&](const char* t) {
            for (int i = 0; i < 4; ++i)
                b.push_back(std::byte(t[i]));
        };
        const auto data = std::uint32_t(samples.size() * 2);
        tag("RIFF");
        put(36 + data, 4);
        tag("WAVE");
        tag("fmt ");
        put(16, 4);
        put(format, 2);
        put(channels, 2);
        put(rate, 4);
        put(byte_rate, 4);
        put(block_align, 2);
        put(bits, 2);
        tag("data");
        put(data, 4);
        for (std::int16_t s : samples)
            put(std::uint16_t(s), 2);
        return b;
    }
};

std::string error_of(const std::vector<std::byte>& bytes) {
    try {
        parse_wav(bytes, "x.wav");
    } catch (const SpeechError& e) {
        return e.what();
    }
    return "no error";
}

TEST(SpeechWav, ReadsWhatWriteWavWrote) {
    const std::vector<std::int16_t> samples = {0, 1, -1, 12345, -32768, 32767};
    const auto path = std::filesystem::current_path() / "speech_roundtrip.wav";
    write_wav(path, samples);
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

TEST(SpeechWav, ReadWavNamesAMissingFile) {
    try {
        read_wav("no/such/file.wav");
        FAIL();
    } catch (const SpeechError& e) {
        EXPECT_THAT(e.what(), HasSubstr("no/such/file.wav: cannot open"));
    }
}

constexpr const char* kGrammar =
    "#JSGF V1.0;\ngrammar g;\npublic <c> = start | pause | unfreeze | select <n> sph particles;\n"
    "<n> = one | two | three;\n";

TEST(SpeechRecogniser, ErrorsNameTheModelPaths) {
    RecogniserOptions options;
    options.model = "/no/model";
    try {
        Recogniser recogniser(kGrammar, options);
        FAIL();
    } catch (const SpeechError& e) {
        EXPECT_THAT(e.what(), HasSubstr("no acoustic model at /no/model"));
    }
    options = {};
    options.dictionary = "/no/dict";
    EXPECT_THROW(Recogniser(kGrammar, options), SpeechError);
    options = {};
    options.arguments = {{"-no_such_option", "1"}};
    EXPECT_THROW(Recogniser(kGrammar, options), SpeechError);
}

TEST(SpeechRecogniser, SpellsWordsTheDictionaryLacksAndRefusesOthers) {
    Recogniser recogniser(kGrammar);
    EXPECT_THAT(recogniser.spelled_words(), ::testing::ElementsAre("sph", "unfreeze"));
    try {
        Recogniser bad("#JSGF V1.0;\ngrammar g;\npublic <c> = go to x2;\n");
        FAIL();
    } catch (const SpeechError& e) {
        EXPECT_THAT(e.what(), HasSubstr("the grammar's word 'x2' is not in the dictionary"));
    }
}

TEST(SpeechRecogniser, SilenceIsNoCommand) {
    Recogniser recogniser(kGrammar);
    const std::vector<std::int16_t> silence(kSampleRate, 0);
    const Recognition r = recogniser.recognise(silence);
    EXPECT_TRUE(r.text.empty()) << r.text;
    EXPECT_FALSE(r.accepted);
    EXPECT_DOUBLE_EQ(r.seconds, 1.0);
    EXPECT_TRUE(recogniser.listen(silence).empty());
}

TEST(SpeechInputs, DummyHandsOutWhatItWasGivenInOrder) {
    DummySpeech dummy(
        {{.text = "start", .confidence = 1, .accepted = true, .error = {}, .seconds = 1}});
    dummy.say({.text = "pause", .confidence = 0.2, .accepted = false, .error = {}, .seconds = 1});
    SpeechInput& input = dummy;
    EXPECT_FALSE(input.finished());
    EXPECT_EQ(input.poll()->text, "start");
    EXPECT_EQ(input.poll()->text, "pause");
    EXPECT_FALSE(input.poll());
    EXPECT_TRUE(input.finished());
}

std::vector<Recognition> drain(SpeechInput& input) {
    std::vector<Recognition> all;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!input.finished() && std::chrono::steady_clock::now() < deadline) {
        while (auto r = input.poll())
            all.push_back(*r);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    while (auto r = input.poll())
        all.push_back(*r);
    return all;
}

// One WAV file with three utterances and silence between them, then a file that is not there:
// three recognitions in order, then one error naming the file.
TEST(SpeechInputs, FileSpeechCutsAFileIntoUtterancesAndReportsBadFiles) {
    const auto dir = std::filesystem::current_path() / "speech_file_input";
    std::filesystem::create_directories(dir);
    const auto wav = dir / "three.wav";
    // Each phrase with a second of silence after it: longer than the half second of silence
    // that ends an utterance (-vad_postspeech 50 frames).
    std::string command = "set -e; cd " + dir.string() +
                          "; i=0; for p in start pause "
                          "'select two s p h particles'; do espeak-ng -v en-us+klatt3 -s 160 "
                          "--stdout \"$p\" | sox -q -V1 -t wav - -r 16000 -c 1 -b 16 $i.wav pad "
                          "0.5 1; i=$((i+1)); done; sox 0.wav 1.wav 2.wav three.wav";
    const std::filesystem::path script = dir / "speak.sh";
    std::ofstream(script) << command << "\n";
    ASSERT_EQ(std::system(("bash " + script.string()).c_str()), 0)
        << "apt-get install espeak-ng sox";
    FileSpeech files(kGrammar, {wav, dir / "missing.wav"});
    const std::vector<Recognition> heard = drain(files);
    ASSERT_EQ(heard.size(), 4u);
    EXPECT_EQ(heard[0].text, "start");
    EXPECT_EQ(heard[1].text, "pause");
    EXPECT_EQ(heard[2].text, "select two sph particles");
    EXPECT_THAT(heard[3].error, HasSubstr("missing.wav: cannot open"));
}

TEST(SpeechInputs, MicrophoneErrorsNameTheDevice) {
    // This machine has no sound server: opening a device fails with one line naming it.
    try {
        MicrophoneSpeech microphone(kGrammar, {}, "no_such_device");
        SUCCEED() << "a device opened";
    } catch (const SpeechError& e) {
        EXPECT_THAT(e.what(), HasSubstr("cannot open 'no_such_device'"));
    }
}

}  // namespace
}  // namespace viper::steering::speech
