// speech_recognition_test.cpp — the command language spoken (issue 15 §4, thesis §5.3):
// espeak-ng speaks 65 different commands of every kind (and 18 on an SPH scene) into 16 kHz WAV
// files, PocketSphinx restricted to jsgf(words) recognises them, and parse() of the recognised text
// must give the command that parse() of the typed phrase gives, for at least 90% of them; no phrase
// may turn into a command of another kind. docs/speech.md has the figures.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "libcompute/steering/speech/speech.hpp"
#include "steering/language_vocabularies.hpp"

namespace viper::steering::speech {
namespace {

constexpr std::uint64_t kSeed = 3;

// Every command kind of the language, with filters, numbers, percentages and vectors.
const std::vector<std::string> kDemPhrases = {
    "start", "pause", "step", "step five times", "reset", "exit", "switch to the next data set",
    "switch to data set drop", "run twenty steps", "resume the simulation",
    // selection
    "select all spheres", "select sixteen spheres", "select ten random spheres", "select none",
    "clear the selection", "select everything",
    "select all spheres with radius larger than zero point five",
    "select twenty spheres with velocity dot y smaller than minus one",
    "select the spheres with density equal to two thousand",
    "select objects with mass greater than three",
    "select five random balls with position dot x less than zero",
    "select all spheres whose friction is equal to zero point three",
    // modification
    "double the time step", "halve the time step", "set the gravity dot y to minus five",
    "increase the radius by ten percent", "decrease the friction by twenty five percent",
    "multiply the density by three", "divide the mass by two",
    "add zero point five to the velocity dot x", "subtract one from the stiffness",
    "set the time step to zero point zero zero one", "reduce the normal damping to zero point two",
    "raise the external force dot z by four",
    "set the gravity to zero comma minus nine point eight one comma zero",
    // objects
    "add one hundred spheres", "add twelve objects", "add a sphere", "remove the selected objects",
    "delete the selection",
    // colouring
    "visualize velocity", "visualize the radius from zero to one", "visualize nothing",
    "colour by density", "visualize the velocity dot y from minus two to two",
    // gravity
    "enable gravity", "disable gravity", "freeze the gravity", "release the gravity",
    "gravity follows the camera on", "gravity follows the camera off", "turn the gravity off",
    // print, materials, pointer and camera modes
    "print the time step", "what is the velocity", "print the density", "summarize the materials",
    "fine tune the stiffness", "fine tune the gravity dot y", "move the boundary", "push",
    "camera two hands", "camera one hand", "camera mode shoulders", "stop", "help"};

// An SPH dam break: its own types, attributes and parameters.
const std::vector<std::string> kSphPhrases = {
    "start",
    "switch to data set dam break",
    "select fifty particles",
    "select all fluid particles with pressure larger than one thousand",
    "select ten random particles with velocity dot y smaller than zero",
    "double the viscosity",
    "increase the smoothing length by five percent",
    "set the rest density to one thousand",
    "halve the surface tension",
    "multiply the tait stiffness by two",
    "add twenty particles",
    "remove the selected objects",
    "visualize the pressure",
    "visualize the density from nine hundred to one thousand one hundred",
    "print the gas constant",
    "disable gravity",
    "fine tune the wall stiffness",
    "camera one hand"};

// espeak-ng's Klatt voice: its formant voice (the default) is recognised far worse by the
// en-us model (51 of 65 against 63 of 65, docs/speech.md "Tuning").
constexpr const char* kVoice = "-v en-us+klatt3 -s 160";

std::filesystem::path speak(const std::vector<std::string>& phrases, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::current_path() / ("speech_" + name);
    std::filesystem::create_directories(dir);
    const std::filesystem::path script = dir / "speak.sh";
    {
        std::ofstream out(script);
        out << "set -e\n";
        for (std::size_t i = 0; i < phrases.size(); ++i) {
            out << "espeak-ng " << kVoice << " --stdout '" << phrases[i]
                << "' | sox -R -q -V1 -t wav - -r 16000 -c 1 -b 16 " << (dir / std::to_string(i))
                << ".wav\n";
        }
    }
    const int status = std::system(("bash " + script.string()).c_str());
    if (status != 0) {
        ADD_FAILURE() << "espeak-ng | sox failed (" << status
                      << "): apt-get install espeak-ng sox (setup.sh TEST_PACKAGES)";
    }
    return dir;
}

struct Heard {
    Recognition recognition;
    double seconds = 0;  // decoding time
};

// Recognises every file, on two threads (one recogniser each).
std::vector<Heard> recognise_all(const std::string& grammar, const std::filesystem::path& dir,
                                 std::size_t count) {
    std::vector<Heard> heard(count);
    auto work = [&](std::size_t first) {
        Recogniser recogniser(grammar);
        for (std::size_t i = first; i < count; i += 2) {
            const auto samples = read_wav(dir / (std::to_string(i) + ".wav"));
            const auto begin = std::chrono::steady_clock::now();
            heard[i].recognition = recogniser.recognise(samples);
            heard[i].seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        }
    };
    std::thread second(work, 1);
    work(0);
    second.join();
    return heard;
}

void check_spoken(const Vocabulary& words, const std::vector<std::string>& phrases,
                  const std::string& name) {
    for (const std::string& phrase : phrases) {
        ASSERT_TRUE(parse(phrase, words).command)
            << "the table's phrase does not parse: " << phrase;
        ASSERT_EQ(phrase.find('\''), std::string::npos) << phrase;
    }
    const std::filesystem::path dir = speak(phrases, name);
    const std::vector<Heard> heard = recognise_all(jsgf(words), dir, phrases.size());
    std::size_t right = 0, accepted_right = 0;
    double decoding = 0, audio = 0;
    for (std::size_t i = 0; i < phrases.size(); ++i) {
        const Recognition& r = heard[i].recognition;
        decoding += heard[i].seconds;
        audio += r.seconds;
        const Command expected = *parse(phrases[i], words, {.seed = kSeed}).command;
        const ParseResult got = parse(r.text, words, {.seed = kSeed});
        if (got.command && *got.command == expected) {
            ++right;
            accepted_right += r.accepted;
            continue;
        }
        std::printf("miss: \"%s\" heard as \"%s\" (confidence %.2f%s) → %s\n", phrases[i].c_str(),
                    r.text.c_str(), r.confidence, r.accepted ? "" : ", not applied",
                    got.command ? describe(*got.command).c_str() : got.error.c_str());
        // A misheard number or name is tolerable; another kind of command is not.
        if (got.command) {
            EXPECT_EQ(got.command->index(), expected.index())
                << "\"" << phrases[i] << "\" heard as \"" << r.text << "\" is another command";
        }
    }
    const double rate = double(right) / double(phrases.size());
    std::printf(
        "%s: %zu of %zu commands recognised (%.1f%%), %zu of them accepted; %.2f s "
        "decoding per utterance of %.2f s\n",
        name.c_str(), right, phrases.size(), 100 * rate, accepted_right,
        decoding / double(phrases.size()), audio / double(phrases.size()));
    EXPECT_GE(rate, 0.9);
}

TEST(SpeechRecognition, EspeakCommandsOnADemSceneGiveTheTypedCommands) {
    check_spoken(vocabularies::dem_words(), kDemPhrases, "dem");
}

TEST(SpeechRecognition, EspeakCommandsOnAnSphSceneGiveTheTypedCommands) {
    check_spoken(vocabularies::sph_words(), kSphPhrases, "sph");
}

}  // namespace
}  // namespace viper::steering::speech
