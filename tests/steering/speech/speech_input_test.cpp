// speech_input_test.cpp — the recogniser's errors and the speech inputs behind SpeechInput (thesis
// §2.2: an interface, an implementation, a dummy).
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
                          "--stdout \"$p\" | sox -R -q -V1 -t wav - -r 16000 -c 1 -b 16 $i.wav pad "
                          "0.5 1; i=$((i+1)); done; sox -R 0.wav 1.wav 2.wav three.wav";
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
