// simulator.hpp — the abstract simulator base: owns its data, runs its control sequence in its
// own thread, and applies commands between iterations (thesis §3.1).
//
// "A simulator is the sole owner of, and thus the only instance allowed to modify, any
// simulation data" and "is always running in its own thread" (§3.1). Its main loop:
//
//   while running
//     process command queue             (every pending command, in submission order)
//     while simulating (for this pass)
//       finish_device_work()            (e.g. clFinish of the previous iteration)
//       for each item in the control sequence: execute it
//
// so commands are applied only between iterations, never while the control sequence runs.
// A simulator starts paused: submit Start (or Step) to simulate.
//
//   class MySimulator : public viper::Simulator {
//   public:
//       MySimulator() : Simulator("mine") {
//           control_sequence().register_step("integrate", [this] { integrate(); });
//           control_sequence().program({"integrate"});
//       }
//       ~MySimulator() override { shutdown(); }  // stop the thread before members go away
//   };
//   MySimulator simulator;
//   simulator.start_thread();
//   simulator.submit(viper::commands::Step{100});
//   simulator.wait_until_idle(std::chrono::seconds(10));
//   simulator.stop();  // rethrows what failed in the simulator thread
//
// Failures. An exception from a control sequence step, finish_device_work() or another hook is
// fatal: the simulator thread stores it, ends, and the exception reaches the caller through
// stop(), the wait functions and rethrow_if_failed(). A command that cannot be applied (unknown
// group, attribute, parameter, data set or step; index out of range; wrong value type) is not:
// it changes nothing, is recorded as a CommandError (command_errors(), the error handler) and
// the simulator goes on, so a typo in a steering command does not end a long run. A Custom or
// Read command that throws is reported the same way (what it changed before throwing stays). The
// commands drained together with a fatal failure are dropped.
//
// Threads. submit(), the state queries and the wait functions may be called from any thread.
// start_thread(), stop(), run_iterations(), control_sequence() and destruction belong to the
// thread that controls the simulator (the application).
//
// The surface every simulator offers its users (the viewer, steering, a remote bridge), local or
// remote: data sets with their groups and parameters, commands (add, remove, modify, switch),
// the named step programs, the simulated clock, and copy_to_host(). A device particle simulator
// fills it in through ParticleSimulator (libcompute/simulators/particle/).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/simulator/command.hpp"
#include "libcompute/runtime/simulator/command_queue.hpp"
#include "libcompute/runtime/simulator/control_sequence.hpp"

namespace viper {

// A command that was rejected and skipped.
struct CommandError {
    std::uint64_t iteration = 0;  // completed iterations when it was applied
    std::string command;          // describe(command)
    std::string message;          // what failed, naming the group/attribute/parameter
};

// A control sequence a simulator offers under a name ("thesis", "fast", ...).
struct NamedProgram {
    std::string name;
    std::vector<std::string> steps;
};
// The program called `name`, or null.
const NamedProgram* find_program(const std::vector<NamedProgram>& programs, std::string_view name);
// "thesis, fused, fast": the names, for error messages.
std::string program_names(const std::vector<NamedProgram>& programs);
// The steps of the program `name`; Error "<label> program 'name' is unknown (a, b, c)".
const std::vector<std::string>& program_steps(const std::vector<NamedProgram>& programs,
                                              std::string_view name, std::string_view label);

class Simulator {
  public:
    virtual ~Simulator();  // stops and joins the thread; never throws
    Simulator(const Simulator&) = delete;
    Simulator& operator=(const Simulator&) = delete;

    const std::string& name() const { return name_; }

    // ---- data (thesis §2.3) ----
    // Other threads (the viewer) may read attributes while holding attribute.lock(); only the
    // simulator (its steps and commands) changes the data while it runs.
    DataSets& data_sets() { return data_sets_; }
    const DataSets& data_sets() const { return data_sets_; }

    // ---- control sequence (thesis §3.1) ----
    // Usable while no thread runs, or from inside the simulator's steps and commands; other
    // threads reprogram a running simulator with commands::ProgramSequence. Else Error.
    ControlSequence& control_sequence();

    // ---- step programs ----
    // The named control sequences this simulator offers, its default first (reprogram with
    // commands::ProgramSequence{program.steps}).
    const std::vector<NamedProgram>& programs() const { return programs_; }

    // ---- the simulated clock, from any thread ----
    // Steps completed since the start of the run (a restart continues the count) and the
    // simulated time, the sum of dt over them; set_clock() for a restart, while no thread runs.
    std::uint64_t steps() const { return steps_.load(std::memory_order_acquire); }
    double time() const { return time_.load(std::memory_order_acquire); }
    void set_clock(std::uint64_t steps, double time);

    // Brings the host attributes of the active data set up to date with the simulation state
    // (a device simulator copies its buffers; the default does nothing: the host holds the
    // state). From the simulator thread, or while no thread runs.
    virtual void copy_to_host() {}

    // ---- commands, from any thread ----
    void submit(Command command);
    // Rejected commands so far, oldest first; take_ also forgets them.
    std::vector<CommandError> command_errors() const;
    std::vector<CommandError> take_command_errors();
    // Called in the simulator thread for each rejected command (after it was recorded).
    void set_command_error_handler(std::function<void(const CommandError&)> handler);

    // ---- for Custom commands that change the data's structure (steering operations) ----
    // Tell the simulator what the command changed, as the built-in commands do: objects added to
    // or removed from `group` of the active data set, a parameter set. From inside a command (the
    // simulator thread) or while no thread runs; else Error.
    void objects_changed(ObjectGroup& group);
    void parameter_changed(const std::string& name);

    // ---- running in its own thread ----
    // Starts the simulator thread (paused). Error if a thread exists already: after a Stop
    // command or a failure, call stop() before starting again.
    void start_thread();
    // Ends the main loop after the current iteration, joins the thread, and rethrows (once) an
    // exception that ended it. Commands not yet processed stay queued. No-op without a thread.
    // Not from the simulator thread (submit commands::Stop there).
    void stop();
    bool thread_running() const { return thread_active_.load(std::memory_order_acquire); }

    // ---- running without a thread (tests, batch runs) ----
    // Runs `count` iterations in the caller's thread, processing the queue before the first and
    // after every iteration as the thread does; simulates regardless of Start/Pause/Step (which
    // only set the mode the thread uses); a Stop command ends it early. Returns the number of
    // iterations run; exceptions propagate. Error while a thread exists (also one that ended:
    // stop() it first). run_iterations(0) applies the pending commands.
    std::uint64_t run_iterations(std::uint64_t count);

    // ---- state, from any thread ----
    std::uint64_t iteration() const { return iteration_.load(std::memory_order_acquire); }
    // True while no iteration runs or is about to run (device work finished).
    bool is_paused() const { return paused_.load(std::memory_order_acquire); }
    // Wait until iteration() >= n, or until all submitted commands were processed and the
    // simulator is paused (after a Stop command: and its thread has ended). Return false on timeout
    // or if no thread runs that could get there; rethrow a stored simulator-thread exception. Not
    // from the simulator thread.
    bool wait_until_iteration(std::uint64_t n, std::chrono::nanoseconds timeout);
    bool wait_until_idle(std::chrono::nanoseconds timeout);
    void rethrow_if_failed() const;

  protected:
    // `programs`: what programs() offers, the default first; may be empty.
    explicit Simulator(std::string name, std::vector<NamedProgram> programs = {});
    // One step of `dt` is done (the simulator's steps call it once per step).
    void advance_clock(double dt);
    // For destructors of derived simulators: stop the thread before their members go away
    // (the base destructor runs too late for steps bound to derived members). Never throws.
    void shutdown() noexcept;

    // ---- hooks, called in the simulator thread; the defaults do nothing ----
    // Before every iteration and before the thread sleeps or exits: wait for queued device work.
    virtual void finish_device_work() {}
    // Around every batch of commands (only when there is one): before, e.g. to copy device data
    // to the host so commands act on current values; after, e.g. to upload what they changed —
    // not called when the batch holds only Read and lifecycle commands (Start, Pause, Step,
    // Stop), which change no data.
    virtual void before_commands() {}
    virtual void after_commands() {}
    // After AddObjects/RemoveObjects changed a group of the active data set (resize buffers).
    virtual void on_objects_changed(ObjectGroup& group);
    virtual void on_data_set_switched() {}
    virtual void on_reset() {}
    // After SetParameter/ModifyParameter; `name` as given in the command ("gravity.y").
    virtual void on_parameter_changed(const std::string& name);

  private:
    enum class Mode { Paused, Running, Stepping };
    struct Applier;  // std::visit visitor over Command, in simulator.cpp
    class LoopScope;

    void thread_main();
    void process_commands();
    void reject(const Command& command, const std::string& message);
    void iterate();
    void finish_if_pending();
    void publish_paused(bool paused);
    bool in_simulator_thread() const;
    void require_other_thread(const char* function) const;
    void require_command_context(const char* function) const;
    template <class Predicate>
    void wait_state(std::chrono::nanoseconds timeout, Predicate predicate);

    std::string name_;
    std::vector<NamedProgram> programs_;
    DataSets data_sets_;
    ControlSequence sequence_;
    CommandQueue queue_;

    // Simulator-thread state (whoever runs the loop).
    Mode mode_ = Mode::Paused;
    std::uint64_t steps_left_ = 0;
    bool device_work_pending_ = false;

    // Shared state. The counters are written under state_mutex_ so waiters miss no change.
    std::thread thread_;  // touched only by the owning thread (start_thread/stop)
    std::atomic<bool> looping_{false};
    std::atomic<bool> thread_active_{false};
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> paused_{true};
    std::atomic<std::uint64_t> iteration_{0};
    std::atomic<std::uint64_t> steps_{0};  // written by the simulator thread only
    std::atomic<double> time_{0};
    std::atomic<std::uint64_t> submitted_{0};
    std::atomic<std::uint64_t> processed_{0};
    mutable std::mutex state_mutex_;
    std::condition_variable state_changed_;
    std::exception_ptr failure_;                              // guarded by state_mutex_
    std::vector<CommandError> command_errors_;                // guarded by state_mutex_
    std::function<void(const CommandError&)> error_handler_;  // guarded by state_mutex_
};

}  // namespace viper
