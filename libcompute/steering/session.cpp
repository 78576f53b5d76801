#include "libcompute/steering/session.hpp"

#include <utility>

#include "libcompute/runtime/error.hpp"

namespace viper::steering {

// What the callers' threads and the simulator thread share. The commands a session submits
// hold it by shared_ptr, so they stay valid after the session is gone.
struct Session::Shared {
    mutable std::mutex mutex;
    std::vector<std::string> replies;  // guarded by mutex
    std::vector<Command> front_end;    // guarded by mutex
    Vocabulary vocabulary;             // guarded by mutex
    std::uint64_t seed = 1;            // guarded by mutex: the next phrase's ParseOptions::seed
    std::size_t expected_active = 0;   // guarded by mutex: the active set once all switches apply
    OperationState state;              // the simulator thread's only
    CommandLog* log = nullptr;         // appended to from the simulator thread

    void reply(std::string line) {
        const std::lock_guard lock(mutex);
        replies.push_back(std::move(line));
    }
    void record(std::uint64_t iteration, const Command& command) {
        if (log)
            log->append(iteration, command);
    }
};

namespace {

// The next seed of a splitmix64 sequence: every phrase draws its own, so two random selections
// in one session differ while a replay (which carries the seeds) repeats them.
std::uint64_t next_seed(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Commands only the front end carries out.
bool is_front_end(const Command& command) {
    if (const auto* gravity = std::get_if<Gravity>(&command))
        return gravity->change == GravityChange::Freeze ||
               gravity->change == GravityChange::Unfreeze;
    return std::holds_alternative<Visualize>(command) ||
           std::holds_alternative<GravityFollowsCamera>(command) ||
           std::holds_alternative<Pointer>(command) || std::holds_alternative<Help>(command);
}

// Lifecycle commands the front end hears of too (a batch run pauses itself, a viewer shows it).
bool front_end_hears(const Command& command) {
    return is_front_end(command) || std::holds_alternative<Start>(command) ||
           std::holds_alternative<Pause>(command) || std::holds_alternative<Step>(command) ||
           std::holds_alternative<Exit>(command);
}

// The Simulator's own command for a lifecycle command, if it is one.
std::optional<viper::Command> lifecycle(const Command& command, const std::string& switch_name) {
    if (std::holds_alternative<Start>(command))
        return commands::Start{};
    if (std::holds_alternative<Pause>(command))
        return commands::Pause{};
    if (const auto* step = std::get_if<Step>(&command))
        return commands::Step{step->count};
    if (std::holds_alternative<Reset>(command))
        return commands::Reset{};
    if (std::holds_alternative<SwitchDataSet>(command))
        return commands::SwitchDataSet{switch_name};
    if (std::holds_alternative<Exit>(command))
        return commands::Stop{};
    return std::nullopt;
}

}  // namespace

Session::Session(Simulator& simulator, CommandLog* log, std::uint64_t seed)
    : simulator_(simulator), shared_(std::make_shared<Shared>()) {
    shared_->log = log;
    shared_->seed = seed;
    shared_->vocabulary = vocabulary_of(simulator.data_sets());
    shared_->expected_active =
        simulator.data_sets().size() ? simulator.data_sets().active_index() : 0;
    simulator.set_command_error_handler([shared = shared_](const CommandError& error) {
        shared->reply("not applied: " + error.command + ": " + error.message);
    });
}

Session::~Session() {
    simulator_.set_command_error_handler(nullptr);
}

std::string Session::submit_phrase(std::string_view phrase) {
    ParseResult result;
    {
        const std::lock_guard lock(shared_->mutex);
        result = parse(phrase, shared_->vocabulary, {.seed = next_seed(shared_->seed)});
    }
    if (!result.command)
        return result.error.empty() ? "not understood" : result.error;
    submit(*result.command);
    return {};
}

void Session::submit(const Command& command) {
    if (front_end_hears(command)) {
        const std::lock_guard lock(shared_->mutex);
        shared_->front_end.push_back(command);
    }
    std::string switch_name;
    Command logged = command;
    if (const auto* to = std::get_if<SwitchDataSet>(&command)) {
        // "next" is resolved now, against the set the earlier switches will have made active, so
        // the log (and a replay) names the set.
        const std::lock_guard lock(shared_->mutex);
        const DataSets& sets = simulator_.data_sets();
        if (to->name.empty() && sets.size() == 0)
            throw Error("switch to the next data set: there is no data set");
        if (to->name.empty()) {
            shared_->expected_active =
                (shared_->expected_active + 1) % std::max<std::size_t>(sets.size(), 1);
            switch_name = sets.names().at(shared_->expected_active);
        } else {
            switch_name = to->name;
            const auto names = sets.names();
            for (std::size_t i = 0; i < names.size(); ++i)
                if (names[i] == to->name)
                    shared_->expected_active = i;
        }
        logged = SwitchDataSet{switch_name};
    }
    if (auto native = lifecycle(command, switch_name)) {
        // A Read (not a Custom) marks the iteration: it changes nothing on the device, so a
        // replay that leaves out Start and Pause follows the same trajectory.
        simulator_.submit(commands::Read{
            "log " + describe(logged),
            [shared = shared_, logged](const Simulator& s) { shared->record(s.steps(), logged); }});
        simulator_.submit(std::move(*native));
        if (std::holds_alternative<SwitchDataSet>(command)) {
            simulator_.submit(commands::Read{"vocabulary", [shared = shared_](const Simulator& s) {
                                                 Vocabulary words = vocabulary_of(s.data_sets());
                                                 const std::lock_guard lock(shared->mutex);
                                                 shared->vocabulary = std::move(words);
                                             }});
        }
        return;
    }
    if (is_front_end(command))
        return;
    simulator_.submit(commands::Custom{
        describe(command), [shared = shared_, command](Simulator& s) {
            DataSet& data_set = s.data_sets().active();
            const Applied applied = apply_to_data(data_set, command, shared->state);
            shared->record(s.steps(), command);
            for (const std::string& group : applied.resized_groups)
                s.objects_changed(group == data_set.materials().name() ? data_set.materials()
                                                                       : data_set.group(group));
            for (const std::string& parameter : applied.changed_parameters)
                s.parameter_changed(parameter);
            if (!applied.reply.empty())
                shared->reply(applied.reply);
        }});
}

Vocabulary Session::vocabulary() const {
    const std::lock_guard lock(shared_->mutex);
    return shared_->vocabulary;
}

std::vector<std::string> Session::take_replies() {
    const std::lock_guard lock(shared_->mutex);
    return std::exchange(shared_->replies, {});
}

std::vector<Command> Session::take_front_end_commands() {
    const std::lock_guard lock(shared_->mutex);
    return std::exchange(shared_->front_end, {});
}

}  // namespace viper::steering
