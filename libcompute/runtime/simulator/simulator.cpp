// simulator.cpp — main loop, thread lifecycle and command application of the simulator base
// (thesis §3.1). The data commands themselves are applied by data_commands.cpp.
#include "libcompute/runtime/simulator/simulator.hpp"

#include <cstdio>
#include <type_traits>
#include <utility>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/simulator/data_commands.hpp"

namespace viper {

namespace {

// A paused simulator sleeps on the queue until push() or stop() wakes it (no polling; the tests
// rely on the wake-up, not on this timeout).
constexpr std::chrono::hours kPausedSleep{1};

// The simulator whose loop runs in this thread (thread or run_iterations), if any.
thread_local const Simulator* t_looping_simulator = nullptr;

// Rethrows the exception in flight as a viper::Error "PREFIX: MESSAGE" with the original nested.
[[noreturn]] void rethrow_annotated(const std::string& prefix) {
    try {
        throw;
    } catch (const std::exception& error) {
        std::throw_with_nested(Error(prefix + ": " + error.what()));
    } catch (...) {
        std::throw_with_nested(Error(prefix + ": unknown exception"));
    }
}

template <class Function>
void call_hook(const std::string& what, Function&& function) {
    try {
        std::forward<Function>(function)();
    } catch (...) {
        rethrow_annotated(what);
    }
}

// Reads and lifecycle commands change no data: a batch of only those needs no after_commands
// (nothing to upload; the simulator's device state stays valid).
bool may_change_data(const std::vector<Command>& batch) {
    for (const Command& command : batch) {
        if (!std::holds_alternative<commands::Read>(command) &&
            !std::holds_alternative<commands::Start>(command) &&
            !std::holds_alternative<commands::Pause>(command) &&
            !std::holds_alternative<commands::Step>(command) &&
            !std::holds_alternative<commands::Stop>(command)) {
            return true;
        }
    }
    return false;
}

std::chrono::steady_clock::time_point deadline_after(std::chrono::nanoseconds timeout) {
    const auto now = std::chrono::steady_clock::now();
    if (timeout > std::chrono::steady_clock::time_point::max() - now) {
        return std::chrono::steady_clock::time_point::max();
    }
    return now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
}

}  // namespace

// Marks the calling thread as the one running this simulator's loop.
class Simulator::LoopScope {
  public:
    explicit LoopScope(const Simulator& simulator) : previous_(t_looping_simulator) {
        t_looping_simulator = &simulator;
    }
    ~LoopScope() { t_looping_simulator = previous_; }
    LoopScope(const LoopScope&) = delete;
    LoopScope& operator=(const LoopScope&) = delete;

  private:
    const Simulator* previous_;
};

// Applies one command in the loop's thread. Lifecycle commands change the mode; data commands
// go to data_commands.cpp. A command that fails is rejected (reported, skipped); the hook that
// follows a successful data command is simulator code, so its failure is fatal.
struct Simulator::Applier {
    Simulator& simulator;
    const Command& command;

    // Runs `change`; on failure records the command as rejected and returns false.
    template <class Function>
    bool attempt(Function&& change) {
        try {
            std::forward<Function>(change)();
            return true;
        } catch (const std::exception& error) {
            simulator.reject(command, error.what());
        } catch (...) {
            simulator.reject(command, "unknown exception");
        }
        return false;
    }

    void operator()(const commands::Start&) { simulator.mode_ = Mode::Running; }
    void operator()(const commands::Pause&) { simulator.mode_ = Mode::Paused; }
    void operator()(const commands::Step& step) {
        simulator.mode_ = step.count == 0 ? Mode::Paused : Mode::Stepping;
        simulator.steps_left_ = step.count;
    }
    void operator()(const commands::Stop&) {
        simulator.mode_ = Mode::Paused;
        simulator.stop_requested_.store(true, std::memory_order_release);
    }
    void operator()(const commands::ProgramSequence& program) {
        attempt([&] { simulator.sequence_.program(program.steps); });
    }
    void operator()(const commands::Reset& reset) {
        if (attempt([&] { apply_command(simulator.data_sets_, reset); })) {
            call_hook("on_reset", [&] { simulator.on_reset(); });
        }
    }
    void operator()(const commands::SwitchDataSet& to) {
        if (attempt([&] { apply_command(simulator.data_sets_, to); })) {
            call_hook("on_data_set_switched(" + to.name + ")",
                      [&] { simulator.on_data_set_switched(); });
        }
    }
    void operator()(const commands::SetParameter& set) { parameter(set, set.name); }
    void operator()(const commands::ModifyParameter& modify) { parameter(modify, modify.name); }
    void operator()(const commands::ModifyAttribute& modify) {
        attempt([&] { apply_command(simulator.data_sets_, modify); });
    }
    void operator()(const commands::SetAttributeElement& set) {
        attempt([&] { apply_command(simulator.data_sets_, set); });
    }
    void operator()(const commands::AddObjects& add) { objects(add, add.group); }
    void operator()(const commands::RemoveObjects& remove) { objects(remove, remove.group); }
    void operator()(const commands::Custom& custom) {
        attempt([&] {
            if (!custom.apply) {
                throw Error("the command has no function");
            }
            custom.apply(simulator);
        });
    }
    void operator()(const commands::Read& read) {
        attempt([&] {
            if (!read.apply) {
                throw Error("the command has no function");
            }
            read.apply(std::as_const(simulator));
        });
    }

    template <class ParameterCommand>
    void parameter(const ParameterCommand& change, const std::string& name) {
        if (attempt([&] { apply_command(simulator.data_sets_, change); })) {
            call_hook("on_parameter_changed(" + name + ")",
                      [&] { simulator.on_parameter_changed(name); });
        }
    }
    template <class ObjectsCommand>
    void objects(const ObjectsCommand& change, const std::string& group_name) {
        ObjectGroup* group = nullptr;
        if (attempt([&] { group = &apply_command(simulator.data_sets_, change); })) {
            call_hook("on_objects_changed(" + group_name + ")",
                      [&] { simulator.on_objects_changed(*group); });
        }
    }
};

const NamedProgram* find_program(const std::vector<NamedProgram>& programs, std::string_view name) {
    for (const NamedProgram& program : programs)
        if (program.name == name)
            return &program;
    return nullptr;
}

std::string program_names(const std::vector<NamedProgram>& programs) {
    std::string names;
    for (const NamedProgram& program : programs)
        names += (names.empty() ? "" : ", ") + program.name;
    return names;
}

const std::vector<std::string>& program_steps(const std::vector<NamedProgram>& programs,
                                              std::string_view name, std::string_view label) {
    if (const NamedProgram* program = find_program(programs, name))
        return program->steps;
    throw Error(std::string(label) + " program '" + std::string(name) + "' is unknown (" +
                program_names(programs) + ")");
}

Simulator::Simulator(std::string name, std::vector<NamedProgram> programs)
    : name_(std::move(name)), programs_(std::move(programs)) {}

void Simulator::set_clock(std::uint64_t steps, double time) {
    steps_.store(steps, std::memory_order_release);
    time_.store(time, std::memory_order_release);
}

void Simulator::advance_clock(double dt) {
    // One writer (the thread running the loop): load + store, no read-modify-write needed.
    time_.store(time_.load(std::memory_order_relaxed) + dt, std::memory_order_release);
    steps_.store(steps_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

Simulator::~Simulator() {
    if (thread_active_.load(std::memory_order_acquire)) {
        // The derived part is gone already while its steps may still run: a bug of the derived
        // class, made visible here; stopping now is the best that can be done.
        std::fprintf(stderr,
                     "viper: simulator '%s' destroyed while its thread runs; a derived simulator "
                     "must call shutdown() in its destructor\n",
                     name_.c_str());
    }
    shutdown();
}

void Simulator::shutdown() noexcept {
    try {
        stop();
    } catch (...) {
        // A destructor cannot report it; stop() and the wait functions are where it is seen.
    }
    if (thread_.joinable()) {
        thread_.detach();  // only reachable if called from the simulator thread itself
    }
}

void Simulator::objects_changed(ObjectGroup& group) {
    require_command_context("objects_changed");
    on_objects_changed(group);
}

void Simulator::parameter_changed(const std::string& name) {
    require_command_context("parameter_changed");
    on_parameter_changed(name);
}

void Simulator::require_command_context(const char* function) const {
    if (looping_.load(std::memory_order_acquire) && !in_simulator_thread()) {
        throw Error("Simulator '" + name_ + "': " + function +
                    " only from a command or while no thread runs");
    }
}

void Simulator::on_objects_changed(ObjectGroup&) {}

void Simulator::on_parameter_changed(const std::string&) {}

bool Simulator::in_simulator_thread() const {
    return t_looping_simulator == this;
}

void Simulator::require_other_thread(const char* function) const {
    if (in_simulator_thread()) {
        throw Error("Simulator '" + name_ + "': " + function +
                    " cannot be called from the simulator's own thread");
    }
}

ControlSequence& Simulator::control_sequence() {
    if (looping_.load(std::memory_order_acquire) && !in_simulator_thread()) {
        throw Error("Simulator '" + name_ +
                    "': control_sequence() while it runs; submit commands::ProgramSequence");
    }
    return sequence_;
}

// ---- commands ---------------------------------------------------------------------------------

void Simulator::submit(Command command) {
    // Counted before it is queued, so processed_ never overtakes submitted_.
    submitted_.fetch_add(1, std::memory_order_acq_rel);
    queue_.push(std::move(command));
}

std::vector<CommandError> Simulator::command_errors() const {
    const std::lock_guard lock(state_mutex_);
    return command_errors_;
}

std::vector<CommandError> Simulator::take_command_errors() {
    const std::lock_guard lock(state_mutex_);
    return std::exchange(command_errors_, {});
}

void Simulator::set_command_error_handler(std::function<void(const CommandError&)> handler) {
    const std::lock_guard lock(state_mutex_);
    error_handler_ = std::move(handler);
}

void Simulator::reject(const Command& command, const std::string& message) {
    CommandError error{iteration(), describe(command), message};
    std::function<void(const CommandError&)> handler;
    {
        const std::lock_guard lock(state_mutex_);
        command_errors_.push_back(error);
        handler = error_handler_;
    }
    if (handler) {
        call_hook("command error handler", [&] { handler(error); });
    }
}

void Simulator::process_commands() {
    if (queue_.empty()) {
        return;  // the common case in a running simulation: no lock taken
    }
    std::vector<Command> batch = queue_.drain();
    // Counted even if a fatal hook ends the batch early: the rest of it is dropped with the run.
    struct CountProcessed {
        Simulator& simulator;
        std::size_t count;
        ~CountProcessed() {
            {
                const std::lock_guard lock(simulator.state_mutex_);
                simulator.processed_.fetch_add(count, std::memory_order_acq_rel);
                if (simulator.mode_ != Mode::Paused) {
                    simulator.paused_.store(false, std::memory_order_release);
                }
            }
            simulator.state_changed_.notify_all();
        }
    } count_processed{*this, batch.size()};
    call_hook("before_commands", [&] { before_commands(); });
    for (const Command& command : batch) {
        std::visit(Applier{*this, command}, command);
    }
    if (may_change_data(batch)) {
        call_hook("after_commands", [&] { after_commands(); });
    }
}

// ---- the main loop (thesis §3.1) ---------------------------------------------------------------

void Simulator::iterate() {
    call_hook("finish_device_work", [&] { finish_device_work(); });
    device_work_pending_ = true;
    sequence_.run();
    if (mode_ == Mode::Stepping && --steps_left_ == 0) {
        mode_ = Mode::Paused;
    }
    {
        const std::lock_guard lock(state_mutex_);
        iteration_.fetch_add(1, std::memory_order_acq_rel);
    }
    state_changed_.notify_all();
}

void Simulator::finish_if_pending() {
    if (device_work_pending_) {
        call_hook("finish_device_work", [&] { finish_device_work(); });
        device_work_pending_ = false;
    }
}

void Simulator::publish_paused(bool paused) {
    if (paused_.load(std::memory_order_acquire) == paused) {
        return;
    }
    {
        const std::lock_guard lock(state_mutex_);
        paused_.store(paused, std::memory_order_release);
    }
    state_changed_.notify_all();
}

// The loop of thesis §3.1. "while simulating" runs one iteration per pass, so that commands
// (which the thesis processes "between single iterations") are applied before every iteration;
// the check for pending commands is lock-free when there are none.
void Simulator::thread_main() {
    const LoopScope scope(*this);
    std::exception_ptr failure;
    try {
        while (!stop_requested_.load(std::memory_order_acquire)) {
            process_commands();
            if (stop_requested_.load(std::memory_order_acquire)) {
                break;
            }
            if (mode_ == Mode::Paused) {
                finish_if_pending();
                publish_paused(true);
                queue_.wait_for(kPausedSleep);
                continue;
            }
            iterate();
        }
        finish_if_pending();
    } catch (...) {
        try {
            rethrow_annotated("simulator '" + name_ + "' stopped");
        } catch (...) {
            failure = std::current_exception();
        }
    }
    mode_ = Mode::Paused;
    {
        const std::lock_guard lock(state_mutex_);
        failure_ = failure;
        paused_.store(true, std::memory_order_release);
        thread_active_.store(false, std::memory_order_release);
        looping_.store(false, std::memory_order_release);
    }
    state_changed_.notify_all();
}

void Simulator::start_thread() {
    if (thread_.joinable()) {
        throw Error("Simulator '" + name_ +
                    "': start_thread: a simulator thread exists already (call stop() first)");
    }
    if (looping_.exchange(true, std::memory_order_acq_rel)) {
        throw Error("Simulator '" + name_ + "': start_thread during run_iterations");
    }
    mode_ = Mode::Paused;
    steps_left_ = 0;
    stop_requested_.store(false, std::memory_order_release);
    {
        const std::lock_guard lock(state_mutex_);
        thread_active_.store(true, std::memory_order_release);
    }
    try {
        thread_ = std::thread(&Simulator::thread_main, this);
    } catch (...) {
        {
            const std::lock_guard lock(state_mutex_);
            thread_active_.store(false, std::memory_order_release);
            looping_.store(false, std::memory_order_release);
        }
        state_changed_.notify_all();
        throw;
    }
}

void Simulator::stop() {
    require_other_thread("stop()");
    if (thread_.joinable()) {
        stop_requested_.store(true, std::memory_order_release);
        queue_.interrupt();
        thread_.join();
        stop_requested_.store(false, std::memory_order_release);
    }
    std::exception_ptr failure;
    {
        const std::lock_guard lock(state_mutex_);
        failure = std::exchange(failure_, nullptr);
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
}

std::uint64_t Simulator::run_iterations(std::uint64_t count) {
    if (thread_.joinable() && !thread_active_.load(std::memory_order_acquire)) {
        throw Error("Simulator '" + name_ +
                    "': run_iterations: its thread has ended; call stop() first");
    }
    if (looping_.exchange(true, std::memory_order_acq_rel)) {
        throw Error("Simulator '" + name_ +
                    "': run_iterations while its thread (or another run_iterations) runs");
    }
    struct Release {
        Simulator& simulator;
        ~Release() {
            simulator.stop_requested_.store(false, std::memory_order_release);
            simulator.publish_paused(simulator.mode_ == Mode::Paused);
            simulator.looping_.store(false, std::memory_order_release);
        }
    } release{*this};
    const LoopScope scope(*this);
    std::uint64_t done = 0;
    process_commands();
    while (done < count && !stop_requested_.load(std::memory_order_acquire)) {
        iterate();
        ++done;
        process_commands();
    }
    finish_if_pending();
    return done;
}

// ---- waiting, from other threads ---------------------------------------------------------------

template <class Predicate>
void Simulator::wait_state(std::chrono::nanoseconds timeout, Predicate predicate) {
    std::unique_lock lock(state_mutex_);
    state_changed_.wait_until(lock, deadline_after(timeout), [&] {
        return predicate() || failure_ || !thread_active_.load(std::memory_order_acquire);
    });
    if (failure_) {
        std::rethrow_exception(failure_);
    }
}

bool Simulator::wait_until_iteration(std::uint64_t n, std::chrono::nanoseconds timeout) {
    require_other_thread("wait_until_iteration");
    const auto reached = [&] { return iteration_.load(std::memory_order_acquire) >= n; };
    wait_state(timeout, reached);
    return reached();
}

bool Simulator::wait_until_idle(std::chrono::nanoseconds timeout) {
    require_other_thread("wait_until_idle");
    const auto idle = [&] {
        // After a Stop command, idle means the thread has ended.
        const bool exiting = stop_requested_.load(std::memory_order_acquire) &&
                             thread_active_.load(std::memory_order_acquire);
        return processed_.load(std::memory_order_acquire) ==
                   submitted_.load(std::memory_order_acquire) &&
               paused_.load(std::memory_order_acquire) && !exiting;
    };
    wait_state(timeout, idle);
    return idle();
}

void Simulator::rethrow_if_failed() const {
    const std::lock_guard lock(state_mutex_);
    if (failure_) {
        std::rethrow_exception(failure_);
    }
}

}  // namespace viper
