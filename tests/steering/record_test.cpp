// The command log of record and replay (libcompute/steering/record.hpp): every command survives
// the trip to JSON and back unchanged, a log written by CommandLog reads back as written, and a
// malformed log is refused with one message naming the line and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/record.hpp"

namespace viper::steering {
namespace {

// One command of every kind, with the optional fields both set and unset.
std::vector<Command> every_kind() {
    return {Start{},
            Pause{},
            Step{120},
            Reset{},
            Exit{},
            SwitchDataSet{"wet"},
            SwitchDataSet{""},
            Select{.type = "sphere",
                   .count = 16,
                   .random = true,
                   .seed = 42,
                   .filter =
                       Filter{Target::MaterialAttribute, "density", -1, Comparison::Larger, 2500}},
            Select{.type = "",
                   .count = std::nullopt,
                   .random = false,
                   .seed = 0,
                   .filter = Filter{Target::Attribute, "position", 0, Comparison::Smaller, -20.5}},
            Select{.type = "sph_particle", .count = 3, .random = false, .seed = 0, .filter = {}},
            SelectNone{},
            Modify{Target::Parameter, "dt", Op::Mul, {2}},
            Modify{Target::Parameter, "gravity", Op::Assign, {0, -9.81, 0.25}},
            Modify{Target::Attribute, "velocity.x", Op::Add, {-1.5}},
            Modify{Target::MaterialAttribute, "friction", Op::Div, {3}},
            Print{Target::Attribute, "radius"},
            SummarizeMaterials{},
            AddObjects{"sphere", 16, 99, 64},
            RemoveSelected{},
            Visualize{Target::Attribute, "velocity", 0.0, 2.5},
            Visualize{Target::MaterialAttribute, "density", std::nullopt, std::nullopt},
            Gravity{GravityChange::Freeze},
            GravityFollowsCamera{false},
            Pointer{PointerMode::FineTune, Target::Parameter, "gravity"},
            Pointer{PointerMode::CameraShoulders, Target::Parameter, ""},
            Help{}};
}

TEST(CommandJson, EveryKindOfCommandComesBackUnchanged) {
    const auto commands = every_kind();
    std::vector<bool> kind_seen(std::variant_size_v<Command>, false);
    for (const Command& command : commands) {
        const std::string text = to_json_text(command);
        EXPECT_EQ(command_from_json_text(text, "test"), command) << text;
        kind_seen[command.index()] = true;
    }
    for (std::size_t kind = 0; kind < kind_seen.size(); ++kind)
        EXPECT_TRUE(kind_seen[kind]) << "no example of command kind " << kind;
}

TEST(CommandJson, ModifierValuesKeepEveryBitOfTheirDouble) {
    // A replay must apply the very modifier the run applied: 0.1 is not a float, 1/3 has 17
    // significant digits, and neither may be rounded on the way.
    const Command command = Modify{Target::Parameter, "dt", Op::Mul, {0.1, 1.0 / 3.0, 1e-300}};
    EXPECT_EQ(command_from_json_text(to_json_text(command), "test"), command);
}

TEST(CommandLog, ReadsBackWhatItWrote) {
    const auto path = std::filesystem::temp_directory_path() / "viper_record_test.jsonl";
    {
        CommandLog log(path.string(), "hash-1234");
        std::uint64_t step = 0;
        for (const Command& command : every_kind())
            log.append(step += 10, command);
    }
    const CommandLogContents contents = read_command_log(path.string());
    EXPECT_EQ(contents.scene_hash, "hash-1234");
    const auto commands = every_kind();
    ASSERT_EQ(contents.commands.size(), commands.size());
    for (std::size_t i = 0; i < commands.size(); ++i) {
        EXPECT_EQ(contents.commands[i].iteration, 10 * (i + 1));
        EXPECT_EQ(contents.commands[i].command, commands[i]);
    }
    std::filesystem::remove(path);
}

TEST(CommandLog, RefusesAFileItCannotCreate) {
    try {
        CommandLog log("/nonexistent-folder/log.jsonl", "h");
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(),
                     "command log '/nonexistent-folder/log.jsonl': cannot be created");
    }
}

constexpr const char* kHeader = "{\"viper_command_log\": 1, \"scene_hash\": \"h\"}\n";

struct BadLog {
    std::string text;
    std::string message;  // the whole message, or its start when it ends in "..."
};

TEST(CommandLog, RefusesMalformedLogsNamingLineAndField) {
    const std::string h = kHeader;
    const std::vector<BadLog> table = {
        {"", "log: empty, not a viper command log"},
        {"\n  \n", "log: empty, not a viper command log"},
        {"{", "log:1: not JSON (..."},
        {"[1]\n", "log:1: must be an object"},
        {"{\"viper_command_log\": 2, \"scene_hash\": \"h\"}",
         "log:1.viper_command_log: version must be 1"},
        {"{\"viper_command_log\": 1}", "log:1: missing key 'scene_hash'"},
        {"{\"viper_command_log\": 1, \"scene_hash\": 5}", "log:1.scene_hash: must be a string"},
        {h + "{\"iteration\": 1}", "log:2: missing key 'command'"},
        {h + "{\"iteration\": -1, \"command\": {\"start\": {}}}", "log:2.iteration: must be >= 0"},
        {h + "{\"iteration\": 1.5, \"command\": {\"start\": {}}}",
         "log:2.iteration: must be a whole number >= 0"},
        {h + "{\"iteration\": 1, \"command\": {\"start\": {}}, \"extra\": 1}",
         "log:2: unknown key 'extra' (valid: iteration, command)"},
        {h + "{\"iteration\": 1, \"command\": {\"selec\": {}}}",
         "log:2.command: unknown command kind 'selec' (valid: start, pause, step, ..."},
        {h + "{\"iteration\": 1, \"command\": {\"start\": {}, \"pause\": {}}}",
         "log:2.command: must be an object with one key, the command kind"},
        {h + "{\"iteration\": 1, \"command\": {\"start\": {\"now\": true}}}",
         "log:2.command.start: unknown key 'now' (valid: none)"},
        {h + "{\"iteration\": 1, \"command\": {\"step\": {\"count\": \"ten\"}}}",
         "log:2.command.step.count: must be a whole number >= 0"},
        {h + "{\"iteration\": 1, \"command\": {\"step\": {\"count\": 9007199254740993}}}",
         "log:2.command.step.count: must be at most 9007199254740992"},
        {h + "{\"iteration\": 1, \"command\": {\"modify\": {\"target\": \"parameter\", "
             "\"name\": \"dt\", \"op\": \"pow\", \"modifier\": [2]}}}",
         "log:2.command.modify.op: 'pow' is not one of assign, add, sub, mul, div"},
        {h + "{\"iteration\": 1, \"command\": {\"modify\": {\"target\": \"parameter\", "
             "\"name\": \"dt\", \"op\": \"mul\", \"modifier\": [1e400]}}}",
         "log:2: not JSON (..."},  // nlohmann refuses the overflow itself
        {h + "{\"iteration\": 1, \"command\": {\"modify\": {\"target\": \"parameter\", "
             "\"name\": \"dt\", \"op\": \"mul\", \"modifier\": []}}}",
         "log:2.command.modify.modifier: must be an array of 1 to 4 numbers"},
        {h + "{\"iteration\": 1, \"command\": {\"select\": {\"type\": \"sphere\", \"random\": "
             "false, \"seed\": 1, \"filter\": {\"target\": \"attribute\", \"name\": \"radius\", "
             "\"component\": 3, \"comparison\": \"larger\", \"value\": 1}}}}",
         "log:2.command.select.filter.component: must be -1 (magnitude), 0, 1 or 2"},
        {h + "{\"iteration\": 1, \"command\": {\"switch_data_set\": {\"name\": \"" +
             std::string(300, 'x') + "\"}}}",
         "log:2.command.switch_data_set.name: longer than 256 characters"},
        {h + "{\"iteration\": 5, \"command\": {\"start\": {}}}\n{\"iteration\": 2, \"command\": "
             "{\"start\": {}}}",
         "log:3.iteration: goes back (2 after 5)"},
    };
    for (const BadLog& bad : table) {
        try {
            static_cast<void>(parse_command_log(bad.text, "log"));
            ADD_FAILURE() << "accepted: " << bad.text;
        } catch (const Error& error) {
            const std::string message = error.what();
            if (bad.message.ends_with("...")) {
                EXPECT_TRUE(message.starts_with(bad.message.substr(0, bad.message.size() - 3)))
                    << message;
            } else {
                EXPECT_EQ(message, bad.message);
            }
        }
    }
}

}  // namespace
}  // namespace viper::steering
