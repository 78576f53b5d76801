// Specification of ControlSequence: named steps run in the programmed order (thesis §3.1).
#include "libcompute/runtime/simulator/control_sequence.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"

namespace viper {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

class ControlSequenceTest : public ::testing::Test {
  protected:
    ControlSequenceTest() {
        for (const char* name : {"broad_phase", "collide", "integrate"}) {
            sequence.register_step(name, [this, name] { ran.emplace_back(name); });
        }
    }

    ControlSequence sequence;
    std::vector<std::string> ran;
};

TEST_F(ControlSequenceTest, RunsTheProgrammedStepsInProgrammedOrder) {
    sequence.program({"integrate", "broad_phase", "collide"});
    sequence.run();
    EXPECT_THAT(ran, ElementsAre("integrate", "broad_phase", "collide"));
    EXPECT_THAT(sequence.steps(), ElementsAre("integrate", "broad_phase", "collide"));
}

TEST_F(ControlSequenceTest, AnUnprogrammedSequenceDoesNothing) {
    sequence.run();
    EXPECT_TRUE(ran.empty());
    EXPECT_TRUE(sequence.steps().empty());
}

TEST_F(ControlSequenceTest, AStepMayBeProgrammedSeveralTimes) {
    sequence.program({"collide", "integrate", "collide"});
    sequence.run();
    EXPECT_THAT(ran, ElementsAre("collide", "integrate", "collide"));
}

TEST_F(ControlSequenceTest, RegisteringANameTwiceFails) {
    try {
        sequence.register_step("collide", [] {});
        FAIL() << "expected viper::Error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("'collide'"));
        EXPECT_THAT(error.what(), HasSubstr("already registered"));
    }
    EXPECT_THROW(sequence.register_step("", [] {}), Error);
    EXPECT_THROW(sequence.register_step("empty", nullptr), Error);
}

TEST_F(ControlSequenceTest, AnUnknownStepNameFailsNamingItAndTheRegisteredStepsAndKeepsTheProgram) {
    sequence.program({"collide"});
    try {
        sequence.program({"integrate", "integrat"});
        FAIL() << "expected viper::Error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("unknown step 'integrat'"));
        EXPECT_THAT(error.what(), HasSubstr("broad_phase, collide, integrate"));
    }
    EXPECT_THAT(sequence.steps(), ElementsAre("collide"));
    sequence.run();
    EXPECT_THAT(ran, ElementsAre("collide"));
}

TEST_F(ControlSequenceTest, ListsRegisteredSteps) {
    EXPECT_TRUE(sequence.has_step("collide"));
    EXPECT_FALSE(sequence.has_step("explode"));
    EXPECT_THAT(sequence.registered_steps(), ElementsAre("broad_phase", "collide", "integrate"));
}

TEST_F(ControlSequenceTest, AFailingStepIsReportedWithItsNameAndTheOriginalMessage) {
    sequence.register_step("explode", [] { throw std::runtime_error("boom"); });
    sequence.program({"collide", "explode", "integrate"});
    try {
        sequence.run();
        FAIL() << "expected viper::Error";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(), "control sequence step 'explode': boom");
        // The original exception stays available, nested.
        try {
            std::rethrow_if_nested(error);
            FAIL() << "expected a nested exception";
        } catch (const std::runtime_error& original) {
            EXPECT_STREQ(original.what(), "boom");
        }
    }
    EXPECT_THAT(ran, ElementsAre("collide")) << "the steps after the failing one are skipped";
}

TEST_F(ControlSequenceTest, ReprogrammingInsideAStepTakesEffectOnTheNextRun) {
    sequence.register_step("reprogram", [this] {
        ran.emplace_back("reprogram");
        sequence.program({"integrate"});
    });
    sequence.program({"reprogram", "collide"});
    sequence.run();
    EXPECT_THAT(ran, ElementsAre("reprogram", "collide"));
    ran.clear();
    sequence.run();
    EXPECT_THAT(ran, ElementsAre("integrate"));
}

}  // namespace
}  // namespace viper
