// session.hpp — one user's steering of one simulator: the layer the viewer, `viper run --steer`
// and the remote bridge share (thesis §2.1: input systems never touch the simulator directly).
//
// A Session turns phrases (typed, spoken, scripted) and commands into simulator commands:
//   - lifecycle (start, pause, step, reset, switch data set, exit) → the Simulator's commands;
//   - selection, modification, print, summarize, add, remove, enable/disable gravity → the data
//     operations (operations.hpp), run in the simulator thread between iterations;
//   - what belongs to the front end (visualize, camera and pointer modes, gravity following the
//     camera and its freeze, help) → front_end_commands(), for the viewer to act on.
// Every command that reaches the simulator is logged with the iteration it was applied at
// (record.hpp), so `viper run --replay` reproduces the steered run bit for bit.
//
//   steering::Session session(simulator);
//   if (auto error = session.submit_phrase("select 16 spheres"); !error.empty()) show(error);
//   for (const std::string& line : session.take_replies()) show(line);
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/simulator/simulator.hpp"
#include "libcompute/steering/command.hpp"
#include "libcompute/steering/language.hpp"
#include "libcompute/steering/operations.hpp"
#include "libcompute/steering/record.hpp"

namespace viper::steering {

class Session {
  public:
    // The simulator must outlive the session. `log` (may be null) receives every applied
    // command; it must outlive the session too.
    explicit Session(Simulator& simulator, CommandLog* log = nullptr, std::uint64_t seed = 1);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Parses and submits. Returns "" when submitted, else the one-line error (nothing applied).
    std::string submit_phrase(std::string_view phrase);
    // Submits a command (from the parser, a replay, a remote host, the pointer).
    void submit(const Command& command);

    // The words phrases may use (the active data set's; refreshed after a switch).
    Vocabulary vocabulary() const;

    // Lines for the user from applied commands (print, counts, rejections), oldest first.
    std::vector<std::string> take_replies();
    // Commands only the front end can carry out (Visualize, Pointer, GravityFollowsCamera,
    // Gravity freeze/unfreeze, Help), and the lifecycle commands it hears of too (Start, Pause,
    // Step, Exit: these also went to the simulator), oldest first.
    std::vector<Command> take_front_end_commands();

  private:
    struct Shared;  // state the simulator thread and the callers share
    Simulator& simulator_;
    std::shared_ptr<Shared> shared_;
};

}  // namespace viper::steering
