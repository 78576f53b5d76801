// speech.hpp — offline speech recognition of the command language (thesis §5.3), with
// PocketSphinx restricted to the JSGF grammar that language.hpp generates, so a recognised
// phrase is always one that parse() accepts (docs/speech.md).
//
// As every input system (§2.2), speech sits behind an interface with a dummy: SpeechInput is
// polled for Recognitions; MicrophoneSpeech listens (`viper --speech`), FileSpeech reads WAV
// files (tests, demos; the reader is wav.hpp), DummySpeech hands out what it was given. The
// recognised text goes through the same parser as typed text; a result below the confidence
// threshold is shown, not applied (Recognition::accepted).
//
//   speech::MicrophoneSpeech microphone(steering::jsgf(words));
//   if (auto heard = microphone.poll(); heard && heard->accepted)
//   session.submit_phrase(heard->text);
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "libcompute/steering/speech/wav.hpp"

namespace viper::steering::speech {

struct Recognition {
    std::string text;       // the words heard, one space between them; empty: nothing in grammar
    double confidence = 0;  // how well `text` fits the sound, 0..1 (speech.cpp, docs/speech.md)
    bool accepted = false;  // text not empty and confidence >= RecogniserOptions::threshold
    std::string error;      // set instead of text when an input failed (a bad file, a lost device)
    double seconds = 0;     // the utterance's length
};

struct RecogniserOptions {
    std::filesystem::path model = "/usr/share/pocketsphinx/model/en-us/en-us";
    std::filesystem::path dictionary = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
    double threshold = 0.4;  // below: shown, not applied
    // Further PocketSphinx options ("-beam", "1e-60"), after the tuned defaults of speech.cpp.
    std::vector<std::pair<std::string, std::string>> arguments;
};

// One decoder restricted to one grammar. Not thread-safe: each SpeechInput owns its own.
class Recogniser {
  public:
    // Throws SpeechError naming the model and dictionary paths when PocketSphinx cannot start,
    // and the word when the grammar uses one that neither the dictionary nor spelling covers.
    explicit Recogniser(std::string_view jsgf, RecogniserOptions options = {});
    ~Recogniser();
    Recogniser(Recogniser&&) noexcept;
    Recogniser& operator=(Recogniser&&) noexcept;

    // One whole utterance, 16 kHz mono.
    Recognition recognise(std::span<const std::int16_t> samples);

    // A stream cut into utterances by voice activity: every utterance that ended within
    // `samples`, in order. finish() ends the one still open.
    std::vector<Recognition> listen(std::span<const std::int16_t> samples);
    std::optional<Recognition> finish();

    // The grammar's words that the dictionary lacks, said as two words it has ("unfreeze" as
    // "un freeze") or letter by letter ("sph" as "s p h").
    const std::vector<std::string>& spelled_words() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The interface of every speech input (§2.2): recognised utterances, oldest first.
class SpeechInput {
  public:
    virtual ~SpeechInput() = default;
    // The next recognition, if one is waiting; never blocks.
    virtual std::optional<Recognition> poll() = 0;
    // True when no recognition will come any more (a file input that has read everything).
    virtual bool finished() const = 0;
};

// Hands out the recognitions it was given (tests, front ends without a microphone).
class DummySpeech final : public SpeechInput {
  public:
    DummySpeech() = default;
    explicit DummySpeech(std::vector<Recognition> recognitions);
    void say(Recognition recognition);
    std::optional<Recognition> poll() override;
    bool finished() const override;

  private:
    mutable std::mutex mutex_;
    std::deque<Recognition> queue_;
};

// Recognises on a thread of its own and queues the results (§5.1: none is lost).
class ThreadedSpeech : public SpeechInput {
  public:
    ~ThreadedSpeech() override;
    std::optional<Recognition> poll() override;
    bool finished() const override;

  protected:
    ThreadedSpeech() = default;
    void start(std::thread worker);  // the worker calls push(), then done()
    void push(Recognition recognition);
    void done();
    void join();  // asks the worker to stop and waits; derived destructors call it first
    std::atomic<bool> stop_{false};

  private:
    mutable std::mutex mutex_;
    std::deque<Recognition> queue_;
    bool done_ = false;
    std::thread worker_;
};

// WAV files, in order; each may hold several utterances with silence between them. A file
// that cannot be read yields a Recognition with `error` set, and the next file is read.
class FileSpeech final : public ThreadedSpeech {
  public:
    FileSpeech(std::string_view jsgf, std::vector<std::filesystem::path> files,
               RecogniserOptions options = {});
    ~FileSpeech() override;
};

// The microphone through PulseAudio/ALSA (sphinxad), cut into utterances by voice activity.
class MicrophoneSpeech final : public ThreadedSpeech {
  public:
    // `device` empty: the default input. Throws SpeechError naming the device if it does not
    // open, or what Recogniser throws.
    explicit MicrophoneSpeech(std::string_view jsgf, RecogniserOptions options = {},
                              std::string device = {});
    ~MicrophoneSpeech() override;

  private:
    struct Device;
    std::unique_ptr<Device> device_;
};

}  // namespace viper::steering::speech
