// Specification of read-only commands (commands::Read, the viewer's snapshots): they see the
// simulator const and current host data; a batch of only Reads and lifecycle commands calls
// before_commands (device → host) but not after_commands (nothing to upload), so a simulator's
// device state goes on untouched. A batch with any other command gets both hooks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "recording_simulator.hpp"

namespace viper {
namespace {

using test::RecordingSimulator;
using ::testing::ElementsAre;

TEST(ReadCommand, ABatchOfReadsCopiesToTheHostButUploadsNothing) {
    RecordingSimulator simulator;
    std::vector<std::string> seen;
    const auto read = [&seen](const char* name) {
        return commands::Read{name, [&seen, name](const Simulator&) { seen.emplace_back(name); }};
    };
    simulator.submit(read("first"));
    simulator.submit(read("second"));
    simulator.run_iterations(1);
    EXPECT_THAT(seen, ElementsAre("first", "second"));
    EXPECT_THAT(simulator.command_hooks(), ElementsAre("before@0"));
}

TEST(ReadCommand, LifecycleCommandsChangeNoDataEither) {
    RecordingSimulator simulator;
    simulator.submit(commands::Start{});
    simulator.submit(commands::Read{"snapshot", [](const Simulator&) {}});
    simulator.submit(commands::Step{2});
    simulator.submit(commands::Pause{});
    simulator.run_iterations(1);
    EXPECT_THAT(simulator.command_hooks(), ElementsAre("before@0"));
}

TEST(ReadCommand, ABatchWithAnyOtherCommandGetsBothHooks) {
    RecordingSimulator simulator;
    simulator.submit(commands::Read{"snapshot", [](const Simulator&) {}});
    simulator.submit(commands::Custom{"may change the data", [](Simulator&) {}});
    simulator.run_iterations(1);
    simulator.submit(commands::SetParameter{"time_step", Value{0.25f}});
    simulator.submit(commands::Read{"snapshot", [](const Simulator&) {}});
    simulator.run_iterations(1);
    EXPECT_THAT(simulator.command_hooks(),
                ElementsAre("before@0", "after@0", "before@1", "after@1"));
}

TEST(ReadCommand, SeesTheStateBetweenIterations) {
    // "integrate": position += velocity · time_step = (1, 0, 0) · 0.5 per iteration.
    RecordingSimulator simulator;
    simulator.control_sequence().program({"integrate"});
    float x = -1.f;
    std::uint64_t iteration = 99;
    simulator.run_iterations(3);
    simulator.submit(commands::Read{
        "snapshot", [&](const Simulator& s) {
            const auto& position = s.data_sets().active().group("spheres").attribute("position");
            x = position.at<Float3>(0).x;
            iteration = s.iteration();
        }});
    simulator.run_iterations(0);
    EXPECT_FLOAT_EQ(x, 1.5f);
    EXPECT_EQ(iteration, 3u);
}

TEST(ReadCommand, WithoutAFunctionIsRejectedNamingIt) {
    RecordingSimulator simulator;
    simulator.submit(commands::Read{"snapshot", {}});
    simulator.run_iterations(0);
    const auto errors = simulator.command_errors();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].command, "Read snapshot");
    EXPECT_EQ(errors[0].message, "the command has no function");
    EXPECT_EQ(describe(commands::Read{"", {}}), "Read (no description)");
}

}  // namespace
}  // namespace viper
