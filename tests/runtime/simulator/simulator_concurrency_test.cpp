// Specification of command submission from several threads (thesis §2.1, §3.1): every command
// is applied, each thread's commands in the order it submitted them, and only between
// iterations — never while the control sequence runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "recording_simulator.hpp"

namespace viper {
namespace {

using namespace std::chrono_literals;
using test::RecordingSimulator;

constexpr auto kPatience = 30s;  // generous: thousands of commands under sanitizers

TEST(SimulatorConcurrency, CommandsFromSeveralThreadsAreAllAppliedInOrderBetweenIterations) {
    constexpr int kThreads = 4;
    constexpr int kCommandsPerThread = 200;

    RecordingSimulator simulator;
    simulator.control_sequence().program({"begin", "end"});
    simulator.start_thread();
    simulator.submit(commands::Start{});
    ASSERT_TRUE(simulator.wait_until_iteration(1, kPatience));

    // Written only by commands, i.e. in the simulator thread; read after wait_until_idle.
    std::vector<std::pair<int, int>> applied;  // (thread, sequence number)
    int applied_during_iteration = 0;
    std::vector<std::uint64_t> iterations_seen;

    std::vector<std::thread> producers;
    for (int t = 0; t < kThreads; ++t) {
        producers.emplace_back([&, t] {
            for (int i = 0; i < kCommandsPerThread; ++i) {
                simulator.submit(
                    commands::Custom{"record " + std::to_string(t) + "/" + std::to_string(i),
                                     [&, t, i](Simulator& s) {
                                         auto& recording = static_cast<RecordingSimulator&>(s);
                                         if (recording.in_iteration()) {
                                             ++applied_during_iteration;
                                         }
                                         applied.emplace_back(t, i);
                                         iterations_seen.push_back(s.iteration());
                                     }});
                simulator.submit(commands::ModifyParameter{"gravity.y", Op::Add, 1.0f});
                if (i % 50 == 49) {
                    // Let two iterations pass, so this thread's commands so far are applied
                    // and the rest arrive while the simulation runs.
                    ASSERT_TRUE(
                        simulator.wait_until_iteration(simulator.iteration() + 2, kPatience));
                }
            }
        });
    }
    for (auto& producer : producers) {
        producer.join();
    }
    simulator.submit(commands::Pause{});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    simulator.stop();

    EXPECT_EQ(applied_during_iteration, 0) << "a command ran while the control sequence ran";
    EXPECT_EQ(simulator.torn_reads(), 0)
        << "a parameter changed between two steps of one iteration";
    ASSERT_EQ(applied.size(), static_cast<std::size_t>(kThreads * kCommandsPerThread));
    std::vector<int> next(kThreads, 0);
    for (const auto& [thread, sequence] : applied) {
        EXPECT_EQ(sequence, next[thread]) << "thread " << thread << " out of order";
        next[thread] = sequence + 1;
    }
    EXPECT_TRUE(std::is_sorted(iterations_seen.begin(), iterations_seen.end()));
    EXPECT_LT(iterations_seen.front(), iterations_seen.back()) << "commands were interleaved";
    // -9.81 + 800 additions of 1: exact in float arithmetic up to rounding of -9.81 itself.
    EXPECT_FLOAT_EQ(simulator.gravity_y(), -9.81f + kThreads * kCommandsPerThread);
    EXPECT_TRUE(simulator.command_errors().empty());
}

TEST(SimulatorConcurrency, ParameterChangesNeverBecomeVisibleInsideAnIteration) {
    RecordingSimulator simulator;
    simulator.control_sequence().program({"begin", "a", "end"});
    simulator.start_thread();
    simulator.submit(commands::Start{});
    for (int i = 0; i < 2000; ++i) {
        simulator.submit(commands::SetParameter{"gravity.y", static_cast<float>(i)});
    }
    simulator.submit(commands::Pause{});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    simulator.stop();
    EXPECT_EQ(simulator.torn_reads(), 0);
    EXPECT_EQ(simulator.gravity_y(), 1999.0f);
    EXPECT_EQ(simulator.log().size(), simulator.iteration());
}

TEST(SimulatorConcurrency, StateQueriesAndWaitsFromSeveralThreadsAgree) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.submit(commands::Step{50});
    std::vector<std::thread> waiters;
    std::atomic<int> reached{0};
    for (int t = 0; t < 4; ++t) {
        waiters.emplace_back([&] {
            if (simulator.wait_until_iteration(50, kPatience) && simulator.iteration() >= 50) {
                reached.fetch_add(1);
            }
        });
    }
    for (auto& waiter : waiters) {
        waiter.join();
    }
    EXPECT_EQ(reached.load(), 4);
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), 50u);
    simulator.stop();
}

}  // namespace
}  // namespace viper
