// record.hpp — the log of applied steering commands, and reading it back for a replay.
//
// JSON lines: a header {"viper_command_log": 1, "scene_hash": "..."} and then one line per
// applied command {"iteration": 1200, "command": {"select": {...}}}, iteration being the
// simulator's step count when the command was applied (Simulator::steps(): a restart continues
// it). `viper run scene.json --replay log`
// applies each command at its iteration and so reproduces the steered run bit for bit.
#pragma once

#include <cstdint>
#include <fstream>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/steering/command.hpp"

namespace viper::steering {

struct LoggedCommand {
    std::uint64_t iteration = 0;
    Command command;
};

// Appends to a log file, flushing every line (a crash keeps what was applied). Thread-safe.
class CommandLog {
  public:
    // Error naming the path when it cannot be created.
    CommandLog(std::string path, std::string scene_hash);
    void append(std::uint64_t iteration, const Command& command);
    const std::string& path() const { return path_; }

  private:
    std::string path_;
    std::mutex mutex_;
    std::ofstream file_;
};

struct CommandLogContents {
    std::string scene_hash;
    std::vector<LoggedCommand> commands;  // in the order applied (iterations non-decreasing)
};
// The log's text (`source` names it in errors). InputError naming the source, line and field
// for anything malformed: a hostile file gets a clear refusal, never a crash.
CommandLogContents parse_command_log(std::string_view text, std::string_view source);
CommandLogContents read_command_log(const std::string& path);

// One command as JSON text and back (the log's and, later, the bridge's representation).
std::string to_json_text(const Command& command);
Command command_from_json_text(std::string_view text, std::string_view source);

}  // namespace viper::steering
