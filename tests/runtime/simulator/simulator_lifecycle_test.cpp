// Specification of the Simulator main loop (thesis §3.1): the control sequence runs each
// iteration, lifecycle commands start, step, pause and stop it, and failures in the simulator
// thread reach the caller.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <thread>

#include "libcompute/runtime/error.hpp"
#include "recording_simulator.hpp"

namespace viper {
namespace {

using namespace std::chrono_literals;
using test::RecordingSimulator;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Generous bound for anything that should be immediate; the tests fail instead of hanging.
constexpr auto kPatience = 5s;

// Runs `work` in another thread; true if it returned within kPatience.
bool returns_promptly(std::function<void()> work) {
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> finished = done->get_future();
    std::thread worker([work = std::move(work), done] {
        work();
        done->set_value();
    });
    if (finished.wait_for(kPatience) == std::future_status::ready) {
        worker.join();
        return true;
    }
    worker.detach();  // hung: report it rather than hang the test run
    return false;
}

// ---- the control sequence, without a thread --------------------------------------------------

TEST(SimulatorWithoutThread, RunsTheControlSequenceOncePerIteration) {
    RecordingSimulator simulator;
    EXPECT_EQ(simulator.run_iterations(2), 2u);
    EXPECT_THAT(simulator.log(), ElementsAre("a", "b", "a", "b"));
    EXPECT_EQ(simulator.iteration(), 2u);
    EXPECT_EQ(simulator.device_finishes(), 3u) << "before each iteration and before returning";
}

TEST(SimulatorWithoutThread, HooksSurroundEachBatchOfCommandsOnce) {
    RecordingSimulator simulator;
    simulator.run_iterations(1);  // no commands: no hooks
    simulator.submit(commands::Custom{"one", [](Simulator&) {}});
    simulator.submit(commands::Custom{"two", [](Simulator&) {}});
    simulator.run_iterations(1);
    EXPECT_THAT(simulator.command_hooks(), ElementsAre("before@1", "after@1"));
}

TEST(SimulatorWithoutThread, ReprogrammingBetweenIterationsTakesEffectOnTheNextIteration) {
    RecordingSimulator simulator;
    simulator.run_iterations(1);
    simulator.submit(commands::ProgramSequence{{"c", "a"}});
    simulator.run_iterations(1);
    EXPECT_THAT(simulator.log(), ElementsAre("a", "b", "c", "a"));
}

TEST(SimulatorWithoutThread, AProgramSubmittedByAStepAppliesAfterTheIteration) {
    RecordingSimulator simulator;
    simulator.control_sequence().register_step(
        "switch", [&simulator] { simulator.submit(commands::ProgramSequence{{"c"}}); });
    simulator.control_sequence().program({"a", "switch", "b"});
    simulator.run_iterations(2);
    EXPECT_THAT(simulator.log(), ElementsAre("a", "b", "c"));
}

TEST(SimulatorWithoutThread, CommandsAreAppliedBeforeAndBetweenIterations) {
    RecordingSimulator simulator;
    auto note = [&simulator](const char* text) {
        return commands::Custom{text, [text, &simulator](Simulator&) { simulator.note(text); }};
    };
    simulator.submit(note("before"));
    simulator.control_sequence().register_step("submit",
                                               [&] { simulator.submit(note("between")); });
    simulator.control_sequence().program({"a", "submit"});
    simulator.run_iterations(2);
    EXPECT_THAT(simulator.log(), ElementsAre("before", "a", "between", "a", "between"));
}

TEST(SimulatorWithoutThread, AnUnknownStepInAProgramIsRejectedNamingItAndTheOldProgramKept) {
    RecordingSimulator simulator;
    simulator.submit(commands::ProgramSequence{{"a", "integrat"}});
    simulator.run_iterations(1);
    EXPECT_THAT(simulator.control_sequence().steps(), ElementsAre("a", "b"));
    EXPECT_THAT(simulator.log(), ElementsAre("a", "b"));
    const auto errors = simulator.command_errors();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].command, "ProgramSequence [a, integrat]");
    EXPECT_THAT(errors[0].message, HasSubstr("unknown step 'integrat'"));
    EXPECT_THAT(errors[0].message, HasSubstr("a, b, begin, c, end, explode, integrate"));
}

TEST(SimulatorWithoutThread, AStopCommandEndsRunIterationsEarly) {
    RecordingSimulator simulator;
    simulator.control_sequence().register_step("stop", [&] { simulator.submit(commands::Stop{}); });
    simulator.control_sequence().program({"a", "stop"});
    EXPECT_EQ(simulator.run_iterations(10), 1u);
    simulator.control_sequence().program({"a"});
    EXPECT_EQ(simulator.run_iterations(2), 2u) << "the stop is not remembered";
}

TEST(SimulatorWithoutThread, AFailingStepPropagatesWithItsName) {
    RecordingSimulator simulator;
    simulator.control_sequence().program({"a", "explode", "b"});
    try {
        simulator.run_iterations(3);
        FAIL() << "expected viper::Error";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(), "control sequence step 'explode': boom");
    }
    EXPECT_THAT(simulator.log(), ElementsAre("a"));
    EXPECT_EQ(simulator.iteration(), 0u);
    simulator.control_sequence().program({"b"});
    EXPECT_EQ(simulator.run_iterations(1), 1u) << "the simulator remains usable";
}

TEST(SimulatorWithoutThread, WaitingWithoutAThreadReturnsAtOnce) {
    RecordingSimulator simulator;
    EXPECT_FALSE(simulator.wait_until_iteration(1, 1h));
    EXPECT_TRUE(simulator.wait_until_idle(1h));
    simulator.submit(commands::Start{});
    EXPECT_FALSE(simulator.wait_until_idle(1h)) << "nothing would process the command";
}

// ---- lifecycle commands, in the simulator thread -----------------------------------------------

TEST(SimulatorThread, StartsPausedAndAppliesCommandsSubmittedBeforeTheStart) {
    RecordingSimulator simulator;
    simulator.submit(commands::Step{3});
    EXPECT_TRUE(simulator.is_paused());
    EXPECT_FALSE(simulator.thread_running());
    simulator.start_thread();
    EXPECT_TRUE(simulator.thread_running());
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), 3u);
    simulator.stop();
    EXPECT_FALSE(simulator.thread_running());
}

TEST(SimulatorThread, StepRunsExactlyCountIterationsThenPauses) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.submit(commands::Step{5});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_TRUE(simulator.is_paused());
    EXPECT_EQ(simulator.iteration(), 5u);
    EXPECT_EQ(simulator.log().size(), 10u);

    simulator.submit(commands::Step{3});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), 8u);
    simulator.submit(commands::Step{0});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), 8u);
    simulator.stop();
}

TEST(SimulatorThread, APausedSimulatorHasFinishedItsDeviceWork) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.submit(commands::Step{3});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.device_finishes(), 4u) << "before each iteration and before sleeping";
    simulator.stop();
    EXPECT_EQ(simulator.device_finishes(), 4u) << "nothing was left to finish";
}

TEST(SimulatorThread, AStepCommandWakesAPausedSimulatorAtOnce) {
    // The paused simulator sleeps on the queue (for an hour if nothing comes); the push wakes it.
    RecordingSimulator simulator;
    simulator.start_thread();
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    simulator.submit(commands::Step{1});
    EXPECT_TRUE(simulator.wait_until_iteration(1, kPatience));
    simulator.stop();
}

TEST(SimulatorThread, StartSimulatesUntilPause) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.submit(commands::Start{});
    ASSERT_TRUE(simulator.wait_until_iteration(20, kPatience));
    EXPECT_FALSE(simulator.wait_until_idle(0ms)) << "running is not idle";
    simulator.submit(commands::Pause{});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_TRUE(simulator.is_paused());
    const std::uint64_t paused_at = simulator.iteration();
    EXPECT_GE(paused_at, 20u);

    // Nothing runs while paused: a command processed later sees the same iteration count.
    std::uint64_t seen = 0;
    simulator.submit(commands::Custom{"look", [&seen](Simulator& s) { seen = s.iteration(); }});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(seen, paused_at);
    EXPECT_EQ(simulator.iteration(), paused_at);

    simulator.submit(commands::Start{});
    EXPECT_TRUE(simulator.wait_until_iteration(paused_at + 5, kPatience));
    simulator.stop();
}

TEST(SimulatorThread, AStopCommandEndsTheThreadAndStopJoinsIt) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.submit(commands::Start{});
    simulator.submit(commands::Stop{});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_FALSE(simulator.thread_running());
    EXPECT_THROW(simulator.start_thread(), Error) << "stop() has to join first";
    EXPECT_THROW(simulator.run_iterations(1), Error) << "stop() has to join first";
    simulator.stop();

    const std::uint64_t before = simulator.iteration();
    simulator.start_thread();  // a restarted simulator starts paused again
    simulator.submit(commands::Step{2});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), before + 2);
    simulator.stop();
}

TEST(SimulatorThread, RunIterationsAndOutsideReprogrammingAreRefusedWhileTheThreadRuns) {
    RecordingSimulator simulator;
    simulator.start_thread();
    EXPECT_THROW(simulator.run_iterations(1), Error);
    EXPECT_THROW(simulator.start_thread(), Error);
    EXPECT_THROW(simulator.control_sequence(), Error);
    simulator.submit(commands::ProgramSequence{{"c"}});
    simulator.submit(commands::Step{1});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    simulator.stop();
    EXPECT_THAT(simulator.control_sequence().steps(), ElementsAre("c"));
    EXPECT_THAT(simulator.log(), ElementsAre("c"));
}

TEST(SimulatorThread, CallingStopOrWaitingFromTheSimulatorThreadIsRejected) {
    RecordingSimulator simulator;
    simulator.submit(commands::Custom{"stop from inside", [](Simulator& s) { s.stop(); }});
    simulator.submit(
        commands::Custom{"wait from inside", [](Simulator& s) { s.wait_until_idle(1h); }});
    simulator.start_thread();
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    const auto errors = simulator.command_errors();
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_THAT(errors[0].message, HasSubstr("stop() cannot be called from the simulator"));
    EXPECT_THAT(errors[1].message, HasSubstr("wait_until_idle cannot be called"));
    simulator.stop();
}

// ---- failures in the simulator thread ----------------------------------------------------------

TEST(SimulatorFailure, AnExceptionInAStepStopsTheThreadAndReachesStopWithTheStepName) {
    RecordingSimulator simulator;
    simulator.control_sequence().program({"a", "explode"});
    simulator.start_thread();
    simulator.submit(commands::Start{});
    EXPECT_THROW(simulator.wait_until_iteration(1000, kPatience), Error);
    EXPECT_FALSE(simulator.thread_running()) << "the simulator thread is gone";
    EXPECT_TRUE(simulator.is_paused());
    EXPECT_EQ(simulator.iteration(), 0u);
    EXPECT_THROW(simulator.rethrow_if_failed(), Error) << "stays reported until stop()";
    EXPECT_THROW(simulator.wait_until_idle(kPatience), Error);
    try {
        simulator.stop();
        FAIL() << "stop() should rethrow the failure";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(),
                     "simulator 'recording' stopped: control sequence step 'explode': boom");
    }
    EXPECT_NO_THROW(simulator.stop()) << "a failure is rethrown once";
    EXPECT_NO_THROW(simulator.rethrow_if_failed());

    simulator.control_sequence().program({"a"});
    simulator.start_thread();
    simulator.submit(commands::Step{1});
    EXPECT_TRUE(simulator.wait_until_idle(kPatience)) << "it can be started again";
    simulator.stop();
}

TEST(SimulatorFailure, AFailingFinishDeviceWorkHookIsFatalToo) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.fail_device_work();
    simulator.submit(commands::Step{1});
    EXPECT_THROW(simulator.wait_until_idle(kPatience), Error);
    try {
        simulator.stop();
        FAIL() << "stop() should rethrow the failure";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("finish_device_work: device lost"));
    }
}

TEST(SimulatorFailure, AThrowingCustomCommandIsReportedAndTheSimulatorGoesOn) {
    RecordingSimulator simulator;
    std::vector<CommandError> handled;
    simulator.set_command_error_handler(
        [&handled](const CommandError& e) { handled.push_back(e); });
    simulator.start_thread();
    simulator.submit(commands::Custom{"typo", [](Simulator&) { throw Error("no such thing"); }});
    simulator.submit(commands::Step{2});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), 2u);
    EXPECT_TRUE(simulator.thread_running());
    ASSERT_EQ(handled.size(), 1u);
    EXPECT_EQ(handled[0].command, "Custom typo");
    EXPECT_EQ(handled[0].message, "no such thing");
    EXPECT_EQ(simulator.take_command_errors().size(), 1u);
    EXPECT_TRUE(simulator.command_errors().empty());
    EXPECT_NO_THROW(simulator.stop());
}

// ---- destruction ------------------------------------------------------------------------------

TEST(SimulatorDestruction, WhileRunningReturnsPromptly) {
    auto simulator = std::make_unique<RecordingSimulator>();
    simulator->start_thread();
    simulator->submit(commands::Start{});
    ASSERT_TRUE(simulator->wait_until_iteration(3, kPatience));
    EXPECT_TRUE(returns_promptly([&] { simulator.reset(); }));
}

TEST(SimulatorDestruction, WhilePausedReturnsPromptly) {
    auto simulator = std::make_unique<RecordingSimulator>();
    simulator->start_thread();
    ASSERT_TRUE(simulator->wait_until_idle(kPatience));
    EXPECT_TRUE(returns_promptly([&] { simulator.reset(); }));
}

TEST(SimulatorDestruction, AfterAFailureReturnsPromptlyAndDoesNotThrow) {
    auto simulator = std::make_unique<RecordingSimulator>();
    simulator->control_sequence().program({"explode"});
    simulator->start_thread();
    simulator->submit(commands::Start{});
    EXPECT_THROW(simulator->wait_until_idle(kPatience), Error);
    EXPECT_TRUE(returns_promptly([&] { simulator.reset(); }));
}

TEST(SimulatorDestruction, WithQueuedCommandsAndNoThreadReturnsPromptly) {
    auto simulator = std::make_unique<RecordingSimulator>();
    simulator->submit(commands::Start{});
    EXPECT_TRUE(returns_promptly([&] { simulator.reset(); }));
}

}  // namespace
}  // namespace viper
