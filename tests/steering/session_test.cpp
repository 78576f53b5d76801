// Specification of the steering Session (libcompute/steering/session.hpp): phrases that parse
// reach the simulator and are logged with the step they were applied at; phrases that do not
// parse apply nothing and say why; what only a front end can do goes to the front end; "next"
// data sets are logged by name; a command the data refuses comes back as a reply.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/steering/record.hpp"
#include "libcompute/steering/session.hpp"
#include "operations_support.hpp"
#include "support/test_context.hpp"

namespace viper::steering {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Two data sets of 50 random spheres ("random" and "copy"), so switching can be checked.
DataSets two_sets() {
    DataSets sets;
    testing::random_dem(sets, 50, 11, 2, 20);
    sets.add(sets.get("random").deep_copy("copy"));
    for (DataSet& set : sets.all())
        set.capture_initial();
    return sets;
}

struct SteeringSession : ::testing::Test {
    std::filesystem::path log_path =
        std::filesystem::temp_directory_path() /
        (std::string("viper_session_") +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl");
    dem::DemSimulator simulator{viper::testing::test_context(), two_sets()};
    CommandLog log{log_path.string(), "scene-hash"};
    Session session{simulator, &log};

    ~SteeringSession() override { std::filesystem::remove(log_path); }
};

TEST_F(SteeringSession, APhraseThatParsesIsAppliedAndLoggedAtTheStepItWasAppliedAt) {
    simulator.run_iterations(7);
    EXPECT_EQ(session.submit_phrase("select five spheres"), "");
    simulator.run_iterations(3);
    const auto& group = simulator.data_sets().active().group("spheres");
    EXPECT_EQ(testing::selected(group), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
    const auto replies = session.take_replies();
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_THAT(replies[0], HasSubstr("5"));
    const auto contents = read_command_log(log_path.string());
    EXPECT_EQ(contents.scene_hash, "scene-hash");
    ASSERT_EQ(contents.commands.size(), 1u);
    EXPECT_EQ(contents.commands[0].iteration, 7u);
    const auto* select = std::get_if<Select>(&contents.commands[0].command);
    ASSERT_NE(select, nullptr);
    EXPECT_EQ(select->count, 5u);
    EXPECT_EQ(select->type, "sphere");
}

TEST_F(SteeringSession, APhraseThatDoesNotParseAppliesNothingAndNamesTheWord) {
    const std::string error = session.submit_phrase("select five sphers");
    EXPECT_THAT(error, HasSubstr("sphers"));
    simulator.run_iterations(2);
    EXPECT_TRUE(testing::selected(simulator.data_sets().active().group("spheres")).empty());
    EXPECT_TRUE(session.take_replies().empty());
    EXPECT_TRUE(read_command_log(log_path.string()).commands.empty());
}

TEST_F(SteeringSession, ACommandTheDataRefusesComesBackAsAReplyAndIsNotLogged) {
    // Nothing is selected, so there is nothing whose velocity could double.
    EXPECT_EQ(session.submit_phrase("double the velocity"), "");
    simulator.run_iterations(1);
    const auto replies = session.take_replies();
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_THAT(replies[0], StartsWith("not applied: "));
    EXPECT_TRUE(read_command_log(log_path.string()).commands.empty());
}

TEST_F(SteeringSession, WhatOnlyAFrontEndCanDoGoesToTheFrontEnd) {
    for (const char* phrase : {"visualize velocity", "gravity follows camera on", "freeze gravity",
                               "push", "help", "pause"})
        EXPECT_EQ(session.submit_phrase(phrase), "") << phrase;
    simulator.run_iterations(1);
    const auto front_end = session.take_front_end_commands();
    ASSERT_EQ(front_end.size(), 6u);
    EXPECT_TRUE(std::holds_alternative<Visualize>(front_end[0]));
    EXPECT_EQ(front_end[1], Command(GravityFollowsCamera{true}));
    EXPECT_EQ(front_end[2], Command(Gravity{GravityChange::Freeze}));
    EXPECT_EQ(std::get<Pointer>(front_end[3]).mode, PointerMode::Push);
    EXPECT_TRUE(std::holds_alternative<Help>(front_end[4]));
    EXPECT_TRUE(std::holds_alternative<Pause>(front_end[5]));
    // Only the pause reached the simulator (and the log): the rest changes no simulation data.
    const auto logged = read_command_log(log_path.string()).commands;
    ASSERT_EQ(logged.size(), 1u);
    EXPECT_TRUE(std::holds_alternative<Pause>(logged[0].command));
}

TEST_F(SteeringSession, NextDataSetsAreLoggedByNameSoAReplaySwitchesTheSameWay) {
    EXPECT_EQ(session.submit_phrase("switch to the next data set"), "");
    EXPECT_EQ(session.submit_phrase("switch to the next data set"), "");
    simulator.run_iterations(1);
    EXPECT_EQ(simulator.data_sets().active().name(), "random");
    const auto logged = read_command_log(log_path.string()).commands;
    ASSERT_EQ(logged.size(), 2u);
    EXPECT_EQ(logged[0].command, Command(SwitchDataSet{"copy"}));
    EXPECT_EQ(logged[1].command, Command(SwitchDataSet{"random"}));
}

TEST_F(SteeringSession, ADisabledGravityIsNotRestoredIntoAResetState) {
    auto gravity = [&] {
        return simulator.data_sets().active().parameters().as<Float3>("gravity");
    };
    const Float3 initial = gravity();
    ASSERT_NE(initial, Float3{});
    EXPECT_EQ(session.submit_phrase("disable gravity"), "");
    simulator.run_iterations(1);
    EXPECT_EQ(gravity(), Float3{});
    EXPECT_EQ(session.submit_phrase("reset"), "");
    EXPECT_EQ(session.submit_phrase("enable gravity"), "");  // nothing was disabled since
    simulator.run_iterations(1);
    EXPECT_EQ(gravity(), initial);
    const auto replies = session.take_replies();
    ASSERT_FALSE(replies.empty());
    EXPECT_THAT(replies.back(), StartsWith("not applied: "));
}

TEST_F(SteeringSession, PhrasesFromAnotherThreadReachASimulatorRunningInItsOwn) {
    simulator.start_thread();
    simulator.submit(commands::Start{});
    EXPECT_EQ(session.submit_phrase("select all spheres with radius larger than 0.3"), "");
    EXPECT_EQ(session.submit_phrase("print the radius"), "");
    EXPECT_EQ(session.submit_phrase("pause"), "");
    ASSERT_TRUE(simulator.wait_until_idle(std::chrono::seconds(60)));
    simulator.stop();
    const auto& group = simulator.data_sets().active().group("spheres");
    const auto& radius = group.attribute("radius");
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < group.size(); ++i)
        if (radius.at<float>(i) > 0.3f)
            expected.push_back(i);
    EXPECT_EQ(testing::selected(group), expected);
    EXPECT_EQ(session.take_replies().size(), 2u);  // the count and the mean radius
}

}  // namespace
}  // namespace viper::steering
