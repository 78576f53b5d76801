#include "libcompute/cli/batch_steering.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/language.hpp"
#include "libcompute/steering/record.hpp"
#include "libcompute/steering/session.hpp"

namespace viper::cli {

namespace {

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
// With --steer the run stops at least this often for typed phrases (a few ms of steps).
constexpr std::uint64_t kSteerChunk = 10;
constexpr std::size_t kMaxLine = 4096;  // a phrase is a few dozen characters

// Lines of stdin, read in a thread of their own (poll with a timeout, so it can be joined).
class LineReader {
  public:
    LineReader() : thread_([this] { read(); }) {}
    ~LineReader() {
        stop_.store(true);
        thread_.join();
    }
    // The complete lines read so far, and whether stdin has ended.
    std::vector<std::string> take(bool& ended) {
        const std::lock_guard lock(mutex_);
        ended = ended_;
        return std::exchange(lines_, {});
    }

  private:
    void read() {
        std::string partial;
        char buffer[1024];
        while (!stop_.load()) {
            pollfd input{STDIN_FILENO, POLLIN, 0};
            if (::poll(&input, 1, 50) <= 0)
                continue;
            const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
            const std::lock_guard lock(mutex_);
            if (n <= 0) {
                if (!partial.empty())
                    lines_.push_back(std::move(partial));
                ended_ = true;
                return;
            }
            for (ssize_t i = 0; i < n; ++i) {
                if (buffer[i] == '\n') {
                    lines_.push_back(std::exchange(partial, {}));
                } else if (partial.size() < kMaxLine) {
                    partial += buffer[i];
                }
            }
        }
    }

    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    std::vector<std::string> lines_;  // guarded by mutex_
    bool ended_ = false;              // guarded by mutex_
    std::thread thread_;
};

std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
        text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.remove_suffix(1);
    return text;
}

// "at step 120: select all spheres" / "at 120: ..." → 120 and the phrase.
std::optional<std::pair<std::uint64_t, std::string_view>> timed_phrase(std::string_view line) {
    if (!line.starts_with("at "))
        return std::nullopt;
    std::string_view rest = trim(line.substr(3));
    if (rest.starts_with("step "))
        rest = trim(rest.substr(5));
    std::uint64_t step = 0;
    const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), step);
    if (error != std::errc() || end == rest.data())
        return std::nullopt;
    rest = trim(rest.substr(static_cast<std::size_t>(end - rest.data())));
    if (!rest.starts_with(':'))
        return std::nullopt;
    return std::pair{step, trim(rest.substr(1))};
}

bool is_lifecycle_only(const steering::Command& command) {
    return std::holds_alternative<steering::Start>(command) ||
           std::holds_alternative<steering::Pause>(command) ||
           std::holds_alternative<steering::Step>(command);
}

}  // namespace

struct BatchSteering::State {
    explicit State(Simulator& s) : simulator(s) {}
    Simulator& simulator;
    bool steer = false;
    std::unique_ptr<steering::CommandLog> log;
    std::unique_ptr<steering::Session> session;
    std::string replay_path;
    std::vector<steering::LoggedCommand> replay;
    std::size_t next_replay = 0;
    std::unique_ptr<LineReader> input;
    bool input_ended = false;
    std::multimap<std::uint64_t, std::string> timed;  // phrases waiting for their step
    bool paused = false;
    std::uint64_t pause_at = kNever;  // the end of a `step N`
    bool exit = false;

    void take_input(std::uint64_t step) {
        if (!input)
            return;
        for (const std::string& raw : input->take(input_ended)) {
            const std::string_view line = trim(raw);
            if (line.empty() || line.front() == '#')
                continue;
            if (const auto timed_line = timed_phrase(line)) {
                if (timed_line->first < step)
                    std::cerr << "steer: step " << timed_line->first << " has passed (now " << step
                              << "): applied now\n";
                timed.emplace(std::max(timed_line->first, step), std::string(timed_line->second));
            } else {
                submit(line);
            }
        }
    }
    void submit(std::string_view phrase) {
        if (const std::string error = session->submit_phrase(phrase); !error.empty())
            std::cerr << "steer: " << error << "\n";
    }
    // Applies what was submitted (at this step), then shows the replies and the front end's part.
    void apply(std::uint64_t step) {
        simulator.run_iterations(0);
        for (const std::string& reply : session->take_replies())
            std::cout << reply << "\n";
        for (const steering::Command& command : session->take_front_end_commands()) {
            if (std::holds_alternative<steering::Pause>(command)) {
                paused = true;
            } else if (std::holds_alternative<steering::Start>(command)) {
                paused = false;
                pause_at = kNever;
            } else if (const auto* n = std::get_if<steering::Step>(&command)) {
                paused = n->count == 0;
                pause_at = step + n->count;
            } else if (std::holds_alternative<steering::Exit>(command)) {
                exit = true;
            } else if (std::holds_alternative<steering::Help>(command)) {
                std::cout << steering::help_text(session->vocabulary());
            } else {
                std::cerr << "steer: '" << steering::describe(command)
                          << "' needs the viewer (viper view); nothing applied\n";
            }
        }
        std::cout.flush();
        if (step >= pause_at) {
            paused = true;
            pause_at = kNever;
        }
    }
};

BatchSteering::BatchSteering(Simulator& simulator, const SteeringChoices& choices,
                             const std::string& scene_hash, const std::string& default_record)
    : state_(std::make_unique<State>(simulator)) {
    State& s = *state_;
    s.steer = choices.steer;
    if (!choices.replay.empty()) {
        auto contents = steering::read_command_log(choices.replay);
        if (contents.scene_hash != scene_hash)
            throw Error("--replay " + choices.replay + ": recorded on another scene (scene hash " +
                        contents.scene_hash + ", this scene's " + scene_hash + ")");
        s.replay_path = choices.replay;
        s.replay = std::move(contents.commands);
    }
    const std::string record =
        !choices.record.empty() ? choices.record : (choices.steer ? default_record : "");
    if (!record.empty())
        s.log = std::make_unique<steering::CommandLog>(record, scene_hash);
    s.session = std::make_unique<steering::Session>(simulator, s.log.get());
    if (choices.steer)
        s.input = std::make_unique<LineReader>();
}

BatchSteering::~BatchSteering() = default;

std::string BatchSteering::describe() const {
    const State& s = *state_;
    std::string text = "steering:";
    if (s.steer)
        text += " phrases from stdin ('help' lists them; 'at step N: ...' waits for step N);";
    if (!s.replay_path.empty())
        text +=
            " replaying " + std::to_string(s.replay.size()) + " commands of " + s.replay_path + ";";
    text += s.log ? " recording to " + s.log->path()
                  : std::string(" not recorded (--record FILE records the commands)");
    return text;
}

std::uint64_t BatchSteering::next_stop(std::uint64_t step, std::uint64_t limit) const {
    const State& s = *state_;
    std::uint64_t stop = limit;
    if (s.steer)
        stop = std::min(stop, step + kSteerChunk);
    if (const auto next = s.timed.upper_bound(step); next != s.timed.end())
        stop = std::min(stop, next->first);
    if (s.next_replay < s.replay.size())
        stop = std::min(stop, std::max(s.replay[s.next_replay].iteration, step + 1));
    if (s.pause_at > step)
        stop = std::min(stop, s.pause_at);
    return std::max(stop, std::min(step + 1, limit));
}

bool BatchSteering::at_step(std::uint64_t step) {
    State& s = *state_;
    s.take_input(step);
    for (auto due = s.timed.begin(); due != s.timed.end() && due->first <= step;
         due = s.timed.erase(due))
        s.submit(due->second);
    for (; s.next_replay < s.replay.size() && s.replay[s.next_replay].iteration <= step;
         ++s.next_replay) {
        const steering::Command& command = s.replay[s.next_replay].command;
        if (std::holds_alternative<steering::Exit>(command)) {
            s.exit = true;
            break;
        }
        if (!is_lifecycle_only(command))  // pauses change when, not what, is computed
            s.session->submit(command);
    }
    s.apply(step);
    if (s.paused && !s.exit && s.input)
        std::cerr << "steer: paused at step " << step << " (start, step N or exit)\n";
    while (s.paused && !s.exit) {
        if (!s.input || s.input_ended) {
            std::cerr << "steer: paused at step " << step
                      << " with no more input: the run goes on\n";
            s.paused = false;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        s.take_input(step);
        s.apply(step);
    }
    return !s.exit;
}

}  // namespace viper::cli
