// speech.cpp — PocketSphinx behind speech.hpp (thesis §5.3; docs/speech.md).
#include "libcompute/steering/speech/speech.hpp"

#include <pocketsphinx.h>
#include <sphinxbase/ad.h>
#include <sphinxbase/ckd_alloc.h>
#include <sphinxbase/err.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <set>
#include <sstream>

namespace viper::steering::speech {
namespace {

// ---- PocketSphinx's log ----------------------------------------------------------------------
// PocketSphinx reports through one process-wide callback. Information and warnings (the whole
// configuration, model statistics: hundreds of lines per decoder) are dropped; errors go to
// stderr and are kept, per thread, for the SpeechError that follows them.
thread_local std::string error_line;   // the message being assembled (it comes in pieces)
thread_local std::string last_errors;  // the errors since clear_errors()

bool log_everything = false;  // VIPER_SPEECH_LOG=1: PocketSphinx's whole log, for tuning

void log_callback(void*, err_lvl_t level, const char* format, ...) {
    if (level < ERR_ERROR && !log_everything) {
        return;
    }
    std::array<char, 1024> buffer{};
    va_list arguments;
    va_start(arguments, format);
    std::vsnprintf(buffer.data(), buffer.size(), format, arguments);
    va_end(arguments);
    error_line += buffer.data();
    if (!error_line.empty() && error_line.back() == '\n') {
        std::fprintf(stderr, "pocketsphinx: %s", error_line.c_str());
        error_line.pop_back();
        if (level < ERR_ERROR) {
            error_line.clear();
            return;
        }
        last_errors += (last_errors.empty() ? "" : "; ") + error_line;
        error_line.clear();
    }
}

void quiet_logging() {
    static std::once_flag once;
    std::call_once(once, [] {
        const char* everything = std::getenv("VIPER_SPEECH_LOG");
        log_everything = everything && std::string_view(everything) == "1";
        err_set_logfp(nullptr);  // also the configuration dump of cmd_ln_parse_r
        err_set_callback(log_callback, nullptr);
    });
}
void clear_errors() {
    error_line.clear();
    last_errors.clear();
}
std::string reported_errors() {
    return last_errors.empty() ? std::string() : " (pocketsphinx: " + last_errors + ")";
}

// ---- the grammar's words ------------------------------------------------------------------------
// The words of a JSGF grammar: what is left after removing comments, the header, rule names,
// tags, weights and operators.
std::vector<std::string> jsgf_words(std::string_view jsgf) {
    std::string text;
    for (std::size_t i = 0; i < jsgf.size(); ++i) {
        if (jsgf.substr(i, 2) == "//") {
            i = std::min(jsgf.find('\n', i), jsgf.size());
        } else if (jsgf.substr(i, 2) == "/*") {
            i = std::min(jsgf.find("*/", i + 2), jsgf.size()) + 1;
        } else {
            text += jsgf[i];
        }
    }
    std::set<std::string> words;
    std::istringstream statements(text);
    std::string statement;
    while (std::getline(statements, statement, ';')) {
        std::string body;
        char closing = 0;  // inside <rule>, {tag} or /weight/: skipped up to this character
        for (char c : statement) {
            if (closing) {
                closing = c == closing ? 0 : closing;
            } else if (c == '<') {
                closing = '>';
            } else if (c == '{') {
                closing = '}';
            } else if (c == '/') {
                closing = '/';
            } else {
                body += std::strchr("=|()[]*+", c) ? ' ' : c;
            }
        }
        std::istringstream tokens(body);
        std::string first;
        tokens >> first;
        if (first.empty() || first[0] == '#' || first == "grammar" || first == "import") {
            continue;
        }
        if (first != "public") {
            words.insert(first);
        }
        for (std::string word; tokens >> word;) {
            words.insert(word);
        }
    }
    return {words.begin(), words.end()};
}

// The names of the letters in the dictionary's phones, for words it lacks ("sph": S P H).
constexpr std::array<const char*, 26> kLetterPhones = {"EY",
                                                       "B IY",
                                                       "S IY",
                                                       "D IY",
                                                       "IY",
                                                       "EH F",
                                                       "JH IY",
                                                       "EY CH",
                                                       "AY",
                                                       "JH EY",
                                                       "K EY",
                                                       "EH L",
                                                       "EH M",
                                                       "EH N",
                                                       "OW",
                                                       "P IY",
                                                       "K Y UW",
                                                       "AA R",
                                                       "EH S",
                                                       "T IY",
                                                       "Y UW",
                                                       "V IY",
                                                       "D AH B AH L Y UW",
                                                       "EH K S",
                                                       "W AY",
                                                       "Z IY"};

std::optional<std::string> spelled(const std::string& word) {
    std::string phones;
    for (char c : word) {
        if (c < 'a' || c > 'z') {
            return std::nullopt;
        }
        if (!phones.empty()) {
            phones += ' ';
        }
        phones += kLetterPhones[std::size_t(c - 'a')];
    }
    return phones.empty() ? std::nullopt : std::optional(phones);
}

// The tuned settings (docs/speech.md, "Tuning"), before the caller's RecogniserOptions::arguments.
const std::vector<std::pair<std::string, std::string>> kTunedArguments = {
    // No lattice pass: the grammar search's lattice adds time, not accuracy (same 50 of 65
    // espeak phrases with and without it), and its posterior is not used (see result()).
    {"-bestpath", "no"},
};

double utterance_seconds(std::size_t samples) {
    return double(samples) / kSampleRate;
}

Recognition failure(std::string error) {
    Recognition failed;
    failed.error = std::move(error);
    return failed;
}

}  // namespace

// ---- Recogniser ---------------------------------------------------------------------------------
struct Recogniser::Impl {
    RecogniserOptions options;
    cmd_ln_t* config = nullptr;
    ps_decoder_t* decoder = nullptr;
    std::vector<std::string> spelled;
    bool in_utterance = false;  // listen(): an utterance is started in the decoder
    bool heard_speech = false;  // ... and voice activity was seen in it
    std::size_t utterance_samples = 0;

    ~Impl() {
        if (decoder) {
            ps_free(decoder);
        }
        if (config) {
            cmd_ln_free_r(config);
        }
    }

    std::string paths() const {
        return "model " + options.model.string() + ", dictionary " + options.dictionary.string();
    }

    Recognition result(std::size_t samples) {
        Recognition recognition;
        recognition.seconds = utterance_seconds(samples);
        std::int32_t score = 0;
        if (const char* hypothesis = ps_get_hyp(decoder, &score)) {
            recognition.text = hypothesis;
        }
        // PocketSphinx's lattice posterior (ps_get_prob) is always 1 for a grammar search, so
        // the confidence is the best path's acoustic score per frame: senone scores are
        // normalised to the frame's best, so a path that fits the sound scores near 0 and one
        // forced onto other words far below. Mapped onto 0..1 by exp(score per frame / 50):
        // espeak's in-grammar phrases give 0.4..0.75, out-of-grammar speech 0.33..0.42
        // (docs/speech.md, "Confidence").
        const double per_frame = double(score) / std::max(1, ps_get_n_frames(decoder));
        recognition.confidence =
            recognition.text.empty() ? 0.0 : std::clamp(std::exp(per_frame / 50.0), 0.0, 1.0);
        recognition.accepted =
            !recognition.text.empty() && recognition.confidence >= options.threshold;
        return recognition;
    }
};

Recogniser::Recogniser(std::string_view jsgf, RecogniserOptions options)
    : impl_(std::make_unique<Impl>()) {
    quiet_logging();
    clear_errors();
    impl_->options = std::move(options);
    Impl& impl = *impl_;
    const RecogniserOptions& o = impl.options;
    std::error_code error;
    if (!std::filesystem::is_regular_file(o.model / "mdef", error)) {
        throw SpeechError("speech: no acoustic model at " + o.model.string() +
                          " (no mdef file; Debian package pocketsphinx-en-us)");
    }
    if (!std::filesystem::is_regular_file(o.dictionary, error)) {
        throw SpeechError("speech: no pronunciation dictionary at " + o.dictionary.string() +
                          " (Debian package pocketsphinx-en-us)");
    }
    // The tuned settings, each replaced by the caller's of the same name.
    std::vector<std::pair<std::string, std::string>> settings = kTunedArguments;
    for (const auto& [name, value] : o.arguments) {
        std::erase_if(settings, [&](const auto& setting) { return setting.first == name; });
        settings.emplace_back(name, value);
    }
    std::vector<std::string> arguments = {"-hmm", o.model.string(), "-dict", o.dictionary.string()};
    for (const auto& [name, value] : settings) {
        arguments.push_back(name);
        arguments.push_back(value);
    }
    std::vector<char*> argv;
    for (std::string& argument : arguments) {
        argv.push_back(argument.data());
    }
    impl.config = cmd_ln_parse_r(nullptr, ps_args(), std::int32_t(argv.size()), argv.data(), TRUE);
    if (!impl.config) {
        throw SpeechError("speech: PocketSphinx refuses its options" + reported_errors());
    }
    impl.decoder = ps_init(impl.config);
    if (!impl.decoder) {
        throw SpeechError("speech: PocketSphinx cannot start with " + impl.paths() +
                          reported_errors());
    }
    // A word the dictionary lacks is said as two words it has ("unfreeze": "un" + "freeze"), or
    // letter by letter ("sph").
    auto pronunciation = [&](const std::string& word) -> std::optional<std::string> {
        char* phones = ps_lookup_word(impl.decoder, word.c_str());
        if (!phones) {
            return std::nullopt;
        }
        std::string result = phones;
        ckd_free(phones);
        return result;
    };
    for (const std::string& word : jsgf_words(jsgf)) {
        if (pronunciation(word)) {
            continue;
        }
        std::optional<std::string> phones;
        // Both parts at least two letters long, the first as long as can be.
        for (std::size_t split = word.size() >= 4 ? word.size() - 2 : 0; split >= 2 && !phones;
             --split) {
            const auto first = pronunciation(word.substr(0, split));
            const auto second = first ? pronunciation(word.substr(split)) : std::nullopt;
            if (first && second) {
                phones = *first + " " + *second;
            }
        }
        if (!phones) {
            phones = spelled(word);
        }
        if (!phones) {
            throw SpeechError("speech: the grammar's word '" + word +
                              "' is not in the dictionary " + o.dictionary.string() +
                              " and cannot be spelled (letters a-z only)");
        }
        ps_add_word(impl.decoder, word.c_str(), phones->c_str(), FALSE);
        impl.spelled.push_back(word);
    }
    const std::string grammar(jsgf);
    if (ps_set_jsgf_string(impl.decoder, "steering", grammar.c_str()) != 0 ||
        ps_set_search(impl.decoder, "steering") != 0) {
        throw SpeechError("speech: PocketSphinx cannot use the grammar" + reported_errors());
    }
}

Recogniser::~Recogniser() = default;
Recogniser::Recogniser(Recogniser&&) noexcept = default;
Recogniser& Recogniser::operator=(Recogniser&&) noexcept = default;

const std::vector<std::string>& Recogniser::spelled_words() const {
    return impl_->spelled;
}

Recognition Recogniser::recognise(std::span<const std::int16_t> samples) {
    Impl& impl = *impl_;
    if (impl.in_utterance) {
        ps_end_utt(impl.decoder);
        impl.in_utterance = false;
    }
    clear_errors();
    if (ps_start_utt(impl.decoder) < 0 ||
        ps_process_raw(impl.decoder, samples.data(), samples.size(), FALSE, TRUE) < 0 ||
        ps_end_utt(impl.decoder) < 0) {
        return failure("speech: PocketSphinx cannot decode" + reported_errors());
    }
    return impl.result(samples.size());
}

std::vector<Recognition> Recogniser::listen(std::span<const std::int16_t> samples) {
    // Voice activity is checked every 20 ms, so that an utterance ends where its speech does.
    constexpr std::size_t kChunk = kSampleRate / 50;
    Impl& impl = *impl_;
    std::vector<Recognition> heard;
    for (std::size_t begin = 0; begin < samples.size(); begin += kChunk) {
        const auto chunk = samples.subspan(begin, std::min(kChunk, samples.size() - begin));
        if (!impl.in_utterance) {
            if (ps_start_utt(impl.decoder) < 0) {
                heard.push_back(failure("speech: PocketSphinx cannot start an utterance"));
                return heard;
            }
            impl.in_utterance = true;
            impl.heard_speech = false;
            impl.utterance_samples = 0;
        }
        ps_process_raw(impl.decoder, chunk.data(), chunk.size(), FALSE, FALSE);
        impl.utterance_samples += chunk.size();
        const bool in_speech = ps_get_in_speech(impl.decoder) != 0;
        if (in_speech) {
            impl.heard_speech = true;
        } else if (impl.heard_speech) {
            ps_end_utt(impl.decoder);
            impl.in_utterance = false;
            heard.push_back(impl.result(impl.utterance_samples));
        }
    }
    return heard;
}

std::optional<Recognition> Recogniser::finish() {
    Impl& impl = *impl_;
    if (!impl.in_utterance) {
        return std::nullopt;
    }
    ps_end_utt(impl.decoder);
    impl.in_utterance = false;
    if (!impl.heard_speech) {
        return std::nullopt;
    }
    return impl.result(impl.utterance_samples);
}

// ---- inputs -------------------------------------------------------------------------------------
namespace {

// The oldest queued recognition, if any (the caller holds the queue's lock).
std::optional<Recognition> take_first(std::deque<Recognition>& queue) {
    if (queue.empty()) {
        return std::nullopt;
    }
    Recognition next = std::move(queue.front());
    queue.pop_front();
    return next;
}

}  // namespace

DummySpeech::DummySpeech(std::vector<Recognition> recognitions)
    : queue_(std::make_move_iterator(recognitions.begin()),
             std::make_move_iterator(recognitions.end())) {}

void DummySpeech::say(Recognition recognition) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(recognition));
}
std::optional<Recognition> DummySpeech::poll() {
    std::lock_guard lock(mutex_);
    return take_first(queue_);
}
bool DummySpeech::finished() const {
    std::lock_guard lock(mutex_);
    return queue_.empty();
}

ThreadedSpeech::~ThreadedSpeech() {
    join();
}

void ThreadedSpeech::start(std::thread worker) {
    worker_ = std::move(worker);
}

void ThreadedSpeech::join() {
    stop_ = true;
    if (worker_.joinable()) {
        worker_.join();
    }
}

void ThreadedSpeech::push(Recognition recognition) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(recognition));
}
void ThreadedSpeech::done() {
    std::lock_guard lock(mutex_);
    done_ = true;
}
std::optional<Recognition> ThreadedSpeech::poll() {
    std::lock_guard lock(mutex_);
    return take_first(queue_);
}
bool ThreadedSpeech::finished() const {
    std::lock_guard lock(mutex_);
    return done_ && queue_.empty();
}

FileSpeech::FileSpeech(std::string_view jsgf, std::vector<std::filesystem::path> files,
                       RecogniserOptions options) {
    // The recogniser is made here, so that a model or grammar error throws to the caller.
    auto recogniser = std::make_shared<Recogniser>(jsgf, std::move(options));
    start(std::thread([this, recogniser, files = std::move(files)] {
        for (const std::filesystem::path& file : files) {
            if (stop_) {
                break;
            }
            try {
                const std::vector<std::int16_t> samples = read_wav(file);
                // A second of silence after the file ends its last utterance by voice activity.
                const std::vector<std::int16_t> silence(kSampleRate, 0);
                for (auto part : {std::span(samples), std::span(silence)}) {
                    for (Recognition& heard : recogniser->listen(part)) {
                        push(std::move(heard));
                    }
                }
                if (auto last = recogniser->finish()) {
                    push(std::move(*last));
                }
            } catch (const std::exception& e) {
                push(failure(e.what()));
            }
        }
        done();
    }));
}
FileSpeech::~FileSpeech() {
    join();
}

struct MicrophoneSpeech::Device {
    ad_rec_t* ad = nullptr;
    ~Device() {
        if (ad) {
            ad_stop_rec(ad);
            ad_close(ad);
        }
    }
};

MicrophoneSpeech::MicrophoneSpeech(std::string_view jsgf, RecogniserOptions options,
                                   std::string device)
    : device_(std::make_unique<Device>()) {
    auto recogniser = std::make_shared<Recogniser>(jsgf, std::move(options));
    const std::string shown = device.empty() ? "the default audio input" : "'" + device + "'";
    clear_errors();
    device_->ad = ad_open_dev(device.empty() ? nullptr : device.c_str(), kSampleRate);
    if (!device_->ad) {
        throw SpeechError("speech: cannot open " + shown + " at 16 kHz (PulseAudio)" +
                          reported_errors());
    }
    if (ad_start_rec(device_->ad) < 0) {
        throw SpeechError("speech: cannot start recording from " + shown + reported_errors());
    }
    start(std::thread([this, recogniser, shown] {
        std::vector<std::int16_t> buffer(kSampleRate / 10);  // 100 ms: stop_ is seen quickly
        while (!stop_) {
            const std::int32_t read =
                ad_read(device_->ad, buffer.data(), std::int32_t(buffer.size()));
            if (read < 0) {
                push(failure("speech: lost " + shown + reported_errors()));
                break;
            }
            if (read == 0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
                continue;
            }
            for (Recognition& heard : recogniser->listen(std::span(buffer).first(read))) {
                push(std::move(heard));
            }
        }
        if (auto last = recogniser->finish()) {
            push(std::move(*last));
        }
        done();
    }));
}
MicrophoneSpeech::~MicrophoneSpeech() {
    join();
}

}  // namespace viper::steering::speech
